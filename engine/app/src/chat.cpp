// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/chat.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "toon/app/player.h"
#include "toon/app/take.h"
#include "toon/base/line_input.h"
#include "toon/render/video.h"
#include "toon/talk/input.h"
#include "toon/talk/staging.h"

namespace toon::app {
namespace {

// A headless turn's video rests before and after the speech (seconds).
constexpr double kLeadIn = 0.3;
constexpr double kTail = 0.5;

// Bytes of one line of standard input kept before it is made safe (and cut to talk::kLineBytes):
// an endless line does not grow without bound.
constexpr size_t kRawLineBytes = 64 * 1024;

// The local time, for a file name ("20261214-235452") or to read ("2026-12-14 23:54:52").
std::string now(bool for_file_name) {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  if (for_file_name) {
    std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  } else {
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  }
  return buf;
}

}  // namespace

base::Result<std::unique_ptr<Chat>> Chat::open(const ChatOptions& options,
                                               std::vector<std::string>& notices) {
  std::unique_ptr<Chat> c(new Chat());
  c->options_ = options;
  auto scene = loadScene(options.face, options.sets);
  if (!scene) return scene.error();
  c->scene_ = std::move(scene.value());
  dialog::Options bot_options;
  bot_options.seed = options.seed;
  bot_options.learnf_folder = options.learnf;
  auto bot = talk::loadBot(options.bot, bot_options, notices);
  if (!bot) return bot.error();
  auto responder = talk::makeResponder(options.responder, std::move(bot.value()));
  if (!responder) return responder.error();
  c->conversation_ = std::make_unique<talk::Conversation>(std::move(responder.value()),
                                                          !options.responder.url.empty());
  c->voice_ = std::make_unique<talk::EspeakVoice>(options.voice);
  c->turn_options_.intensity = options.intensity;
  // The transcript is appended to; a place it cannot go is an error now, not lost turns later.
  if (!options.log.empty()) {
    std::error_code ec;
    if (std::filesystem::is_directory(options.log, ec)) {
      return base::Error{options.log, 0, 0, "is a folder; --log takes a file"};
    }
    std::ofstream probe(options.log, std::ios::app);
    if (!probe) {
      return base::Error{options.log, 0, 0,
                         std::string("cannot write the conversation log: ") + std::strerror(errno)};
    }
  }
  return c;
}

base::Result<talk::Turn> Chat::respond(const std::string& line, talk::TurnListener& listener) {
  return talk::runTurn(*conversation_, line, *voice_, turn_options_, listener);
}

base::Result<talk::Turn> Chat::respond(const std::string& line) {
  talk::TurnListener none;
  return respond(line, none);
}

void Chat::log(const talk::Turn& turn, const Notify& notice) {
  if (options_.log.empty()) return;
  std::ofstream out(options_.log, std::ios::app);
  const std::string at = now(false);
  out << "[" << at << "] you: " << turn.input << "\n[" << at << "] " << botName() << ": "
      << turn.reply << "\n";
  out.flush();
  if (!out && !log_failed_) {
    notice(options_.log + ": the conversation log can no longer be written");
    log_failed_ = true;
  }
}

base::Status chatHeadless(Chat& c, std::istream& in, std::FILE* out, const Notify& notice) {
  std::error_code ec;
  std::filesystem::create_directories(c.options().out_dir, ec);
  if (ec) return base::Error{c.options().out_dir, 0, 0, "cannot make the folder: " + ec.message()};
  const bool video = render::ffmpegAvailable();
  const std::string& kind = c.options().take_kind;
  if (!video && kind.empty()) {
    notice(
        "ffmpeg is not installed; each turn is written as PNG frames and a WAV instead of a "
        "video");
  }
  const std::string prefix = c.options().out_dir + "/chat-" + now(true) + "-turn";
  std::string line;
  while (base::readLineBounded(in, line, kRawLineBytes) != base::LineRead::end) {
    std::string changed;
    const std::string clean = talk::sanitizeInput(line, changed);
    if (!changed.empty()) notice(changed);
    if (clean.empty()) {
      notice("(an empty line; type something to say, or quit)");
      continue;
    }
    if (clean == "quit" || clean == "exit" || clean == "bye!") break;
    auto turn = c.respond(clean);
    if (!turn) {
      notice(turn.error().text());
      continue;
    }
    const talk::Turn& t = turn.value();
    for (const std::string& n : t.notices)
      notice(n);
    std::fprintf(out, "%s: %s\n", talk::printable(c.botName()).c_str(),
                 talk::printable(t.reply).c_str());
    std::fflush(out);
    c.log(t, notice);
    // The turn as a video: a moment of rest, the speech with its mood, a moment of rest, idle
    // life throughout; the sound padded with the same silences.
    anim::Animator animator = talk::animatorFor(c.scene().sets, c.options().articulation);
    talk::stageTurn(animator, c.scene().sets, t.spoken.track, t.spoken.utterance.seconds(), t.mood,
                    t.mood_intensity, kLeadIn);
    audio::Pcm sound = pcmOf(t.spoken.utterance);
    const auto silence = [&](double seconds) {
      return static_cast<size_t>(seconds * sound.sample_rate);
    };
    sound.samples.insert(sound.samples.begin(), silence(kLeadIn), int16_t{0});
    sound.samples.insert(sound.samples.end(), silence(kTail), int16_t{0});
    char number[16];
    std::snprintf(number, sizeof number, "%02d", t.number);
    Take take;
    take.scene = &c.scene();
    take.sample = [&animator](double at) { return anim::frameAt(animator, at); };
    take.duration = sound.seconds();
    take.fps = c.options().fps;
    take.render = c.options().render;
    take.label = "turn";
    take.sound = &sound;
    auto r = writeTake(take, prefix + number + (!kind.empty() ? "." + kind : video ? ".mp4" : "/"));
    if (!r) {
      notice(r.error().text());
      continue;
    }
    // The FAP stream beside it, for other MPEG-4 players (unless it is the take).
    if (r.value().format != TakeFormat::fap) {
      if (auto f = writeTake(take, prefix + number + ".fap"); !f) notice(f.error().text());
    }
    const bool moving =
        r.value().format == TakeFormat::video || r.value().format == TakeFormat::frames;
    std::fprintf(
        out, "  %s: %s (%.2f s of speech from %.2f s; %.2f s, %lld %s)%s%s\n",
        moving ? "video" : "take", r.value().path.c_str(), t.spoken.utterance.seconds(), kLeadIn,
        take.duration, static_cast<long long>(r.value().frames),
        r.value().format == TakeFormat::cues_tsv || r.value().format == TakeFormat::cues_json
            ? "cues"
            : "frames",
        r.value().sound_beside.empty() ? "" : ", sound in ", r.value().sound_beside.c_str());
    std::fflush(out);
  }
  return base::Ok{};
}

}  // namespace toon::app
