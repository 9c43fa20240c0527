// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <mutex>
#include <thread>

#include "toon/anim/clock.h"
#include "toon/app/chat.h"
#include "toon/app/chat_overlay.h"
#include "toon/app/say_window.h"
#include "toon/audio/output.h"
#include "toon/face/deform.h"
#include "toon/render/ui_backend.h"
#include "toon/render/window.h"
#include "toon/speech/synthesizer.h"
#include "toon/talk/input.h"
#include "toon/talk/staging.h"

namespace toon::app {
namespace {

// A turn answered on a worker thread, so the face keeps moving (and speaks a streamed reply's
// first sentence) while the rest of the reply is still coming.
struct Answering final : talk::TurnListener {
  struct Piece {
    talk::Spoken spoken;
    std::optional<fap::Expression> mood;
    float intensity = 0;
  };
  std::mutex mutex;
  std::vector<Piece> pieces;                       // spoken, not yet played
  std::optional<base::Result<talk::Turn>> result;  // the whole turn, once answered
  std::thread worker;

  // Each sentence's speech as soon as it is made, while a streamed reply is still coming.
  bool spoken(const talk::Spoken& piece, double, const talk::Turn& turn) override {
    const std::lock_guard<std::mutex> lock(mutex);
    pieces.push_back({piece, turn.mood, turn.mood_intensity});
    return true;
  }

  void start(Chat& c, std::string line) {
    worker = std::thread([this, &c, line = std::move(line)] {
      auto turn = c.respond(line, *this);
      const std::lock_guard<std::mutex> lock(mutex);
      result = std::move(turn);
    });
  }
  ~Answering() {
    if (worker.joinable()) worker.join();
  }
};

}  // namespace

base::Status chatInWindow(Chat& c, const Notify& say) {
  auto window = render::Window::create("toonface chat", 900, 700);
  if (!window) return window.error();
  render::Window& win = *window.value();
  auto ui = render::UiBackend::create(win);
  if (!ui) return ui.error();
  ChatOverlay overlay;
  render::RenderOptions options;
  options.width = win.width();
  options.height = win.height();
  auto renderer = render::Renderer::create(c.scene().face, c.scene().rig, options);
  if (!renderer) return renderer.error();

  // One audio stream for the whole conversation (PulseAudio takes a second to start one); its
  // position is the clock, through the silences too.
  std::string notice;
  std::unique_ptr<audio::Output> output =
      audio::Output::open(speech::kSampleRate, notice, c.options().null_audio);
  say(notice);
  const anim::AudioClock clock = audioClock(*output);

  anim::Animator animator = talk::animatorFor(c.scene().sets, c.options().articulation);
  face::Pose pose = face::restPose(c.scene().rig);
  OverlayState state;
  state.bot_name = c.botName();
  state.status = "toonface: " + notice.substr(std::string("audio: ").size());
  double subtitle_until = 0;
  std::optional<std::string> pending;
  std::unique_ptr<Answering> answering;  // the turn being answered, if one is
  double speech_start = 0, speech_end = 0;
  while (win.isOpen()) {
    win.poll();
    // The sound device vanished (its server killed): said once; the chat goes on in the null sink.
    if (const std::string n = output->takeNotice(); !n.empty()) {
      say(n);
      state.status = "toonface: " + n.substr(std::string("audio: ").size());
    }
    const double t = clock.now();
    if (t > subtitle_until) state.subtitle.clear();
    face::deform(c.scene().rig, anim::frameAt(animator, t), pose);
    renderer.value()->draw(pose);
    win.blockMouse(ui.value()->wantsInput());
    win.show(*renderer.value(), [&] {
      ui.value()->beginFrame();
      pending = overlay.draw(state);
      ui.value()->endFrame();
    });
    if (answering) {
      std::vector<Answering::Piece> pieces;
      std::optional<base::Result<talk::Turn>> result;
      {
        const std::lock_guard<std::mutex> lock(answering->mutex);
        pieces.swap(answering->pieces);
        result.swap(answering->result);
      }
      // Each sentence is played as soon as it is spoken; the first cuts off the last reply.
      for (Answering::Piece& p : pieces) {
        const bool first_piece = speech_end < 0;
        if (first_piece) output->clear();
        const int64_t start_frame = output->enqueue(p.spoken.utterance.pcm);
        // (the clock is frames consumed less the latency: sample F is heard when it reads F)
        const double at = static_cast<double>(start_frame) / output->sampleRate();
        if (first_piece) {
          speech_start = at;
          animator.speech.keys.clear();
        }
        talk::appendShifted(animator.speech, p.spoken.track, at);
        speech_end = at + p.spoken.utterance.seconds();
        talk::setTurnMood(animator, c.scene().sets, p.mood, p.intensity, speech_start, speech_end);
      }
      if (result) {
        answering.reset();  // joins the finished worker
        if (!*result) {
          state.status = result->error().text();
        } else {
          const talk::Turn& turn = result->value();
          for (const std::string& note : turn.notices)
            say(note);
          state.subtitle = turn.reply;
          subtitle_until = speech_end + 1.5;
          state.history.emplace_back(turn.input, turn.reply);
          char status[160];
          std::snprintf(status, sizeof status,
                        "turn %d: reply %.1f ms, voice %.1f ms, mouth ready %.1f ms", turn.number,
                        turn.bot_ms, turn.first_audio_ms, turn.ready_ms);
          state.status = status;
          c.log(turn, say);
        }
      }
    }
    if (!pending) continue;
    std::string n;
    const std::string line = talk::sanitizeInput(*pending, n);
    pending.reset();
    if (line.empty()) continue;
    if (line == "quit" || line == "exit") break;
    if (answering) {
      state.status = "still answering the last line; say it again in a moment";
      continue;
    }
    speech_end = -1;
    state.status = "thinking...";
    answering = std::make_unique<Answering>();
    answering->start(c, line);
  }
  return base::Ok{};
}

}  // namespace toon::app
