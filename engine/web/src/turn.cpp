// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/web/turn.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>
#include <vector>

#include "toon/base/elapsed.h"
#include "toon/base/json_string.h"
#include "toon/talk/staging.h"
#include "toon/web/protocol.h"

namespace toon::web {
namespace {

using Clock = std::chrono::steady_clock;

std::span<const uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

// Streams one turn's FAP frames: frame k (k / fps on the turn's audio timeline) is the animator at
// `base` + k / fps on the session's clock.
class FrameSender {
 public:
  FrameSender(double fps, const anim::Animator& animator, double base, uint16_t turn,
              const Send& send, TurnFigures& figures, Clock::time_point start)
      : fps_(fps),
        animator_(animator),
        base_(base),
        turn_(turn),
        send_(send),
        figures_(figures),
        start_(start) {}

  // Sends the frames before `seconds` not sent yet; false where the connection is gone.
  bool sendUpTo(double seconds) {
    batch_.clear();
    while (static_cast<double>(next_) / fps_ < seconds) {
      const double t = base_ + static_cast<double>(next_) / fps_;
      batch_.push_back(quantised(anim::frameAt(animator_, t)));
      ++next_;
      if (batch_.size() == kMaxFramesPerMessage && !flush()) return false;
    }
    return flush();
  }

 private:
  bool flush() {
    if (batch_.empty()) return true;
    bytes_.clear();
    const auto first = static_cast<uint32_t>(next_ - static_cast<int64_t>(batch_.size()));
    appendFaps(bytes_, turn_, first, batch_, previous_);
    if (figures_.frames == 0) figures_.first_fap_ms = base::msSince(start_);
    figures_.frames += static_cast<int64_t>(batch_.size());
    figures_.fap_bytes += static_cast<int64_t>(bytes_.size());
    batch_.clear();
    return send_(2, bytes_);
  }

  double fps_;
  const anim::Animator& animator_;
  double base_;
  uint16_t turn_;
  const Send& send_;
  TurnFigures& figures_;
  Clock::time_point start_;
  int64_t next_ = 0;
  std::array<int32_t, fap::kFapCount> previous_{};
  std::vector<std::array<int32_t, fap::kFapCount>> batch_;
  std::vector<uint8_t> bytes_;
};

std::string replyMessage(const talk::Turn& turn) {
  char number[32];
  std::snprintf(number, sizeof number, "%.3f", static_cast<double>(turn.mood_intensity));
  const std::string_view name =
      turn.mood ? fap::expressionInfo(*turn.mood).name : std::string_view();
  return "{\"type\":\"reply\",\"turn\":" + std::to_string(static_cast<uint16_t>(turn.number)) +
         ",\"you\":" + base::jsonString(turn.input) + ",\"text\":" + base::jsonString(turn.reply) +
         ",\"mood\":" + (turn.mood ? base::jsonString(name) : std::string("null")) +
         ",\"intensity\":" + (turn.mood ? std::string(number) : std::string("0")) + "}";
}

std::string sentenceMessage(const talk::Turn& turn, std::string_view text) {
  return "{\"type\":\"sentence\",\"turn\":" + std::to_string(static_cast<uint16_t>(turn.number)) +
         ",\"text\":" + base::jsonString(text) + "}";
}

std::string endMessage(uint16_t turn, const TurnFigures& f, int64_t samples) {
  char text[320];
  std::snprintf(text, sizeof text,
                "{\"type\":\"end\",\"turn\":%u,\"seconds\":%.3f,\"samples\":%lld,\"frames\":%lld,"
                "\"fap_bytes\":%lld,\"bot_ms\":%.2f,\"first_audio_ms\":%.2f,"
                "\"first_fap_ms\":%.2f}",
                static_cast<unsigned>(turn), f.seconds, static_cast<long long>(samples),
                static_cast<long long>(f.frames), static_cast<long long>(f.fap_bytes), f.bot_ms,
                f.first_audio_ms, f.first_fap_ms);
  return text;
}

// The turn as WebSocket messages: text and mood first, then notices, audio and the frames whose
// phonemes are settled, as they come.
class WebListener final : public talk::TurnListener {
 public:
  WebListener(const TalkSetup& setup, Session& session, const Send& send, TurnFigures& figures,
              Clock::time_point start)
      : setup_(setup), session_(session), send_(send), figures_(figures), start_(start) {}

  bool started(const talk::Turn& turn) override {
    number_ = static_cast<uint16_t>(turn.number);
    if (!send_(1, bytesOf(replyMessage(turn)))) return false;
    figures_.bot_ms = base::msSince(start_);
    // The turn starts now on the session's clock (the idle layer goes on from turn to turn).
    figures_.clock_start = std::chrono::duration<double>(start_ - session_.opened).count();
    session_.animator.speech = {};
    talk::setTurnMood(session_.animator, setup_.sets, turn.mood, turn.mood_intensity,
                      figures_.clock_start, figures_.clock_start + 1e6);
    frames_.emplace(setup_.fps, session_.animator, figures_.clock_start, number_, send_, figures_,
                    start_);
    return true;
  }
  bool sentence(std::string_view text, const talk::Turn& turn) override {
    return send_(1, bytesOf(sentenceMessage(turn, text)));
  }
  bool notice(const std::string& text) override { return send_(1, bytesOf(noticeMessage(text))); }
  bool audio(std::span<const int16_t> pcm, int64_t first) override {
    bytes_.clear();
    appendAudio(bytes_, number_, static_cast<uint32_t>(first), pcm);
    if (figures_.audio_bytes == 0) figures_.first_audio_ms = base::msSince(start_);
    figures_.audio_bytes += static_cast<int64_t>(bytes_.size());
    return send_(2, bytes_);
  }
  bool wantsSettled() const override { return true; }
  bool settled(const fap::VisemeTrack& track, double until) override {
    session_.animator.speech = talk::shifted(track, figures_.clock_start);
    return frames_->sendUpTo(until);
  }

  // The rest once the turn is spoken: the mood's real end, the frames to the tail's end.
  bool finish(const talk::Turn& turn) {
    figures_.seconds = turn.spoken.utterance.seconds();
    talk::stageTurn(session_.animator, setup_.sets, turn.spoken.track, figures_.seconds, turn.mood,
                    turn.mood_intensity, figures_.clock_start);
    return frames_->sendUpTo(figures_.seconds + kTailSeconds);
  }

 private:
  const TalkSetup& setup_;
  Session& session_;
  const Send& send_;
  TurnFigures& figures_;
  Clock::time_point start_;
  std::optional<FrameSender> frames_;
  std::vector<uint8_t> bytes_;
  uint16_t number_ = 0;  // the turn's number as the protocol carries it
};

}  // namespace

base::Result<Session> openSession(const TalkSetup& setup) {
  auto responder = talk::makeResponder(setup.responder, setup.bot);
  if (!responder) return responder.error();
  Session s{talk::Conversation(std::move(responder.value()), !setup.responder.url.empty()),
            talk::animatorFor(setup.sets, setup.articulation), Clock::now()};
  return s;
}

TurnFigures streamTurn(TalkSetup& setup, Session& session, const std::string& line,
                       const Send& send) {
  const Clock::time_point start = Clock::now();
  TurnFigures figures;
  WebListener listener(setup, session, send, figures, start);
  auto turn = talk::runTurn(session.conversation, line, setup.voice, setup.turn, listener);
  if (!turn) {
    send(1, bytesOf(errorMessage("the voice failed: " + turn.error().text())));
    return figures;
  }
  const talk::Turn& t = turn.value();
  if (t.stopped || !listener.finish(t)) return figures;
  figures.delivered =
      send(1, bytesOf(endMessage(static_cast<uint16_t>(t.number), figures,
                                 static_cast<int64_t>(t.spoken.utterance.pcm.size()))));
  return figures;
}

}  // namespace toon::web
