// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/chat.h"
#include "toon/base/elapsed.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "toon/app/player.h"
#include "toon/app/take.h"
#include "toon/base/utf8.h"
#include "toon/dialog/llm_responder.h"
#include "toon/fap/fap_file.h"
#include "toon/render/video.h"

namespace toon::app {
namespace {

using Clock = std::chrono::steady_clock;

// A headless turn's video rests before and after the speech (seconds).
constexpr double kLeadIn = 0.3;
constexpr double kTail = 0.5;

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

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      out += ' ';
    } else if (c == 0xC2 && i + 1 < text.size() &&
               static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9F) {
      out += ' ';  // a C1 control (U+0080..U+009F), CSI among them
      ++i;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string sanitizeInput(std::string_view line, std::string& notice, size_t max_bytes) {
  std::string out;
  bool replaced = false, cut = false;
  for (size_t i = 0; i < line.size();) {
    const size_t n = base::utf8::length(line, i);
    const bool control = n == 1 && (static_cast<unsigned char>(line[i]) < 0x20 || line[i] == 0x7f);
    if (n == 0 || control) {
      if (!(control && (line[i] == '\t' || line[i] == '\r' || line[i] == '\n'))) replaced = true;
      if (!out.empty() && out.back() != ' ') out += ' ';
      i += n == 0 ? 1 : n;
      continue;
    }
    if (line[i] == ' ' && (out.empty() || out.back() == ' ')) {
      ++i;
      continue;
    }
    if (out.size() + n > max_bytes) {
      cut = true;
      break;
    }
    out.append(line.substr(i, n));
    i += n;
  }
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  notice.clear();
  if (replaced) notice = "characters that are not text were left out";
  if (cut) {
    notice += (notice.empty() ? "" : "; ");
    notice += "the line was cut to its first " + std::to_string(max_bytes) + " bytes";
  }
  return out;
}

fap::Result<std::unique_ptr<Conversation>> Conversation::open(const ChatOptions& options,
                                                              std::vector<std::string>& notices) {
  std::unique_ptr<Conversation> c(new Conversation());
  c->options_ = options;
  auto scene = loadScene(options.face, options.sets);
  if (!scene) return scene.error();
  c->scene_ = std::move(scene.value());
  dialog::Options bot_options;
  bot_options.seed = options.seed;
  bot_options.learnf_folder = options.learnf;
  dialog::Bot bot(bot_options);
  const dialog::LoadReport report = bot.load(options.bot);
  for (const dialog::LoadProblem& p : report.problems)
    notices.push_back(p.text());
  if (bot.categoryCount() == 0) {
    return fap::Error{options.bot, 0, 0, "no AIML categories loaded: nothing to chat with"};
  }
  c->responder_ = std::make_unique<dialog::AimlResponder>(std::move(bot));
  if (!options.responder.empty()) {
    dialog::LlmOptions llm;
    llm.url = options.responder;
    if (!options.model.empty()) llm.model = options.model;
    auto r = dialog::LlmResponder::create(std::move(llm), std::move(c->responder_));
    if (!r) return r.error();
    c->responder_ = std::move(r.value());
    c->streams_ = true;
  }
  // The transcript is appended to; a place it cannot go is an error now, not lost turns later.
  if (!options.log.empty()) {
    std::error_code ec;
    if (std::filesystem::is_directory(options.log, ec)) {
      return fap::Error{options.log, 0, 0, "is a folder; --log takes a file"};
    }
    std::ofstream probe(options.log, std::ios::app);
    if (!probe) {
      return fap::Error{options.log, 0, 0,
                        std::string("cannot write the conversation log: ") + std::strerror(errno)};
    }
  }
  return c;
}

std::string Conversation::botName() const {
  return responder_->name();
}

namespace {

// `piece` played after what `whole` holds: its samples, phonemes and track keys moved on.
void append(Spoken& whole, Spoken piece) {
  speech::Utterance& u = whole.utterance;
  if (u.pcm.empty() && whole.track.keys.empty()) {
    whole = std::move(piece);
    return;
  }
  const auto offset = static_cast<int64_t>(u.pcm.size());
  const double seconds = u.seconds();
  u.pcm.insert(u.pcm.end(), piece.utterance.pcm.begin(), piece.utterance.pcm.end());
  for (speech::PhonemeEvent& p : piece.utterance.phonemes) {
    p.sample += offset;
    u.phonemes.push_back(std::move(p));
  }
  if (u.notice.empty()) u.notice = piece.utterance.notice;
  appendShifted(whole.track, piece.track, seconds);
}

}  // namespace

fap::Result<Turn> Conversation::respond(const std::string& line, const SpokenSink& on_piece) {
  const Clock::time_point start = Clock::now();
  Turn turn;
  turn.number = ++turns_;
  turn.input = line;
  bool first = true;
  const speech::ChunkSink first_audio = [&](std::span<const int16_t> pcm,
                                            std::span<const speech::PhonemeEvent>) {
    if (first && !pcm.empty()) {
      turn.first_audio_ms = base::msSince(start);
      first = false;
    }
    return true;
  };
  const auto takeMood = [&](const std::optional<dialog::Mood>& mood) {
    turn.mood.reset();
    if (mood) {
      turn.mood = fap::expressionByName(mood->emotion);
      turn.mood_intensity = std::min(mood->intensity * options_.intensity, anim::kMaxExaggeration);
    }
  };
  // A streamed reply is spoken sentence by sentence while the rest is still coming.
  std::optional<fap::Error> failed;
  dialog::SentenceSink on_sentence;
  if (streams_) {
    on_sentence = [&](std::string_view sentence, const std::optional<dialog::Mood>& mood) {
      if (failed) return;
      if (turn.spoken.utterance.pcm.empty()) takeMood(mood);
      auto piece = speak(sentence, options_.voice, {}, first_audio);
      if (!piece) {
        failed = piece.error();
        return;
      }
      if (on_piece) on_piece(piece.value(), turn);
      append(turn.spoken, std::move(piece.value()));
    };
  }
  const dialog::Reply reply = responder_->reply(line, on_sentence);
  turn.bot_ms = base::msSince(start);
  if (failed) return *failed;
  turn.reply = reply.text.empty() ? "Hmm." : reply.text;
  for (const std::string& n : reply.notices)
    said_.report(n, turn.notices);
  takeMood(reply.mood);
  if (turn.spoken.utterance.pcm.empty()) {
    auto spoken = speak(turn.reply, options_.voice, {}, first_audio);
    if (!spoken) return spoken.error();
    if (on_piece) on_piece(spoken.value(), turn);
    turn.spoken = std::move(spoken.value());
  }
  // (a voice that is not installed would say so every turn)
  if (const std::string& n = turn.spoken.utterance.notice; !n.empty())
    said_.report(n, turn.notices);
  turn.ready_ms = base::msSince(start);
  return turn;
}

void Conversation::log(const Turn& turn) {
  if (options_.log.empty()) return;
  std::ofstream out(options_.log, std::ios::app);
  const std::string at = now(false);
  out << "[" << at << "] you: " << turn.input << "\n[" << at << "] " << botName() << ": "
      << turn.reply << "\n";
  out.flush();
  if (!out && !log_failed_) {
    std::fprintf(stderr, "toonface chat: %s: the conversation log can no longer be written\n",
                 options_.log.c_str());
    log_failed_ = true;
  }
}

void setTurnMood(anim::Animator& animator, const Scene& scene, std::optional<fap::Expression> mood,
                 float intensity, double start, double end) {
  setMood(animator, scene, mood, mood ? std::max(intensity, 0.3f) : 0.0f, start, end + 1.0);
}

void speakTurn(anim::Animator& animator, const Scene& scene, const Turn& turn, double start) {
  animator.speech = shifted(turn.spoken.track, start);
  setTurnMood(animator, scene, turn.mood, turn.mood_intensity, start,
              start + turn.spoken.utterance.seconds());
}

fap::Status chatHeadless(Conversation& c, std::istream& in, std::FILE* out) {
  std::error_code ec;
  std::filesystem::create_directories(c.options().out_dir, ec);
  if (ec) return fap::Error{c.options().out_dir, 0, 0, "cannot make the folder: " + ec.message()};
  const bool video = render::ffmpegAvailable();
  const std::string& kind = c.options().take_kind;
  if (!video && kind.empty()) {
    std::fprintf(stderr,
                 "toonface chat: ffmpeg is not installed; each turn is written as PNG "
                 "frames and a WAV instead of a video\n");
  }
  const std::string prefix = c.options().out_dir + "/chat-" + now(true) + "-turn";
  std::string line;
  while (std::getline(in, line)) {
    std::string notice;
    const std::string clean = sanitizeInput(line, notice);
    if (!notice.empty()) std::fprintf(stderr, "toonface chat: %s\n", notice.c_str());
    if (clean.empty()) {
      std::fprintf(stderr, "toonface chat: (an empty line; type something to say, or quit)\n");
      continue;
    }
    if (clean == "quit" || clean == "exit" || clean == "bye!") break;
    auto turn = c.respond(clean);
    if (!turn) {
      std::fprintf(stderr, "toonface chat: %s\n", turn.error().text().c_str());
      continue;
    }
    for (const std::string& n : turn.value().notices)
      std::fprintf(stderr, "toonface chat: %s\n", n.c_str());
    std::fprintf(out, "%s: %s\n", printable(c.botName()).c_str(),
                 printable(turn.value().reply).c_str());
    std::fflush(out);
    c.log(turn.value());
    // The turn as a video: a moment of rest, the speech with its mood, a moment of rest, idle
    // life throughout; the sound padded with the same silences.
    const Turn& t = turn.value();
    anim::Animator animator = animatorFor(c.scene(), c.options().articulation);
    speakTurn(animator, c.scene(), t, kLeadIn);
    audio::Pcm sound = pcm(t.spoken.utterance);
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
      std::fprintf(stderr, "toonface chat: %s\n", r.error().text().c_str());
      continue;
    }
    // The FAP stream beside it, for other MPEG-4 players (unless it is the take).
    if (r.value().format != TakeFormat::fap) {
      if (auto f = writeTake(take, prefix + number + ".fap"); !f)
        std::fprintf(stderr, "toonface chat: %s\n", f.error().text().c_str());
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
  return fap::Ok{};
}

}  // namespace toon::app
