// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/talk/turn.h"

#include <algorithm>
#include <chrono>
#include <functional>

#include "toon/anim/layers.h"
#include "toon/base/elapsed.h"
#include "toon/base/utf8.h"
#include "toon/dialog/chat_stream.h"

namespace toon::talk {
namespace {

using Clock = std::chrono::steady_clock;

// While the voice is still speaking, the track's keys are settled this far before the last
// phoneme event known (a transition reaches 35 ms ahead, a closure 45).
constexpr double kSettleSeconds = 0.08;

// Speaks a turn's pieces one after another onto its timeline, telling the listener.
class Speaker {
 public:
  Speaker(Turn& turn, Voice& voice, const TurnOptions& options, TurnListener& listener,
          Clock::time_point start, const std::function<void(const std::string&)>& report)
      : turn_(turn),
        voice_(voice),
        options_(options),
        listener_(listener),
        start_(start),
        report_(report),
        rate_(voice.sampleRate()),
        limit_(static_cast<int64_t>(options.speech_seconds * voice.sampleRate())),
        language_(voice.language()) {}

  // Speaks `text` after what is spoken; false once the turn is over (stopped by the listener, at
  // the speech limit, or the voice failed).
  bool speak(std::string_view text) {
    if (over()) return false;
    piece_start_ = samples_;
    phonemes_.clear();
    const bool settle = listener_.wantsSettled();
    const speech::ChunkSink sink = [&](std::span<const int16_t> pcm,
                                       std::span<const speech::PhonemeEvent> events) {
      if (turn_.stopped) return false;
      const std::span<const int16_t> kept = pcm.first(static_cast<size_t>(
          std::clamp<int64_t>(limit_ - samples_, 0, static_cast<int64_t>(pcm.size()))));
      if (!kept.empty()) {
        if (!heard_) turn_.first_audio_ms = base::msSince(start_);
        heard_ = true;
        if (!listener_.audio(kept, samples_)) turn_.stopped = true;
      }
      samples_ += static_cast<int64_t>(kept.size());
      if (settle) {
        for (const speech::PhonemeEvent& p : events)
          phonemes_.push_back({p.name, static_cast<double>(p.sample) / rate_});
        if (!phonemes_.empty() && !turn_.stopped) {
          const fap::VisemeTrack track = soFar();  // (sets settled_)
          if (!listener_.settled(track, settled_)) turn_.stopped = true;
        }
      }
      return !turn_.stopped && samples_ < limit_;
    };
    auto piece = talk::speak(voice_, text, options_.coarticulation, sink);
    if (turn_.stopped) return false;
    if (!piece) {
      failed = piece.error();
      return false;
    }
    Spoken& p = piece.value();
    language_ = p.utterance.language;
    // Only what was kept is the turn's (the limit stops the voice a chunk late).
    const auto kept = static_cast<size_t>(samples_ - piece_start_);
    if (p.utterance.pcm.size() > kept) {
      p.utterance.pcm.resize(kept);
      std::erase_if(p.utterance.phonemes, [kept](const speech::PhonemeEvent& e) {
        return e.sample >= static_cast<int64_t>(kept);
      });
    }
    if (!p.utterance.notice.empty()) report_(p.utterance.notice);
    if (!listener_.spoken(p, static_cast<double>(piece_start_) / rate_, turn_))
      turn_.stopped = true;
    appendSpoken(turn_.spoken, std::move(p));
    ++pieces_;
    return !over();
  }

  // The pieces spoken so far.
  int pieces() const { return pieces_; }

  bool over() const { return turn_.stopped || failed || samples_ >= limit_; }

  std::optional<base::Error> failed;

 private:
  // The turn's track with the piece being spoken as far as its phonemes are known; sets
  // settled_: a frame is sampled between the keys around it, so it is settled once the key
  // after it is.
  fap::VisemeTrack soFar() {
    const double offset = static_cast<double>(piece_start_) / rate_;
    const double known = static_cast<double>(samples_ - piece_start_) / rate_;
    fap::VisemeTrack track = turn_.spoken.track;
    appendShifted(track, lipsync::visemeTrack(phonemes_, known, language_, options_.coarticulation),
                  offset);
    const double unsettled = offset + std::min(known, phonemes_.back().time) - kSettleSeconds;
    settled_ = 0;
    for (const fap::VisemeKey& k : track.keys)
      if (k.time < unsettled) settled_ = k.time;
    return track;
  }

  Turn& turn_;
  Voice& voice_;
  const TurnOptions& options_;
  TurnListener& listener_;
  Clock::time_point start_;
  const std::function<void(const std::string&)>& report_;
  int rate_;
  int64_t limit_;
  std::string language_;  // the last piece's, for the track of the piece being spoken
  int64_t samples_ = 0;   // the turn's audio kept so far
  int64_t piece_start_ = 0;
  std::vector<lipsync::TimedPhoneme> phonemes_;  // the piece's so far, from its start
  double settled_ = 0;
  bool heard_ = false;
  int pieces_ = 0;
};

}  // namespace

base::Result<Turn> runTurn(Conversation& c, std::string_view line, Voice& voice,
                           const TurnOptions& options, TurnListener& listener) {
  const Clock::time_point start = Clock::now();
  Turn turn;
  turn.number = ++c.turns_;
  turn.input = std::string(line);
  const std::function<void(const std::string&)> report = [&](const std::string& n) {
    if (c.said_.report(n, turn.notices) && !turn.stopped && !listener.notice(n))
      turn.stopped = true;
  };
  Speaker speaker(turn, voice, options, listener, start, report);
  const auto takeMood = [&](const std::optional<dialog::Mood>& mood) {
    turn.mood.reset();
    turn.mood_intensity = 0.0f;
    if (mood) {
      turn.mood = fap::expressionByName(mood->emotion);
      turn.mood_intensity = std::min(mood->intensity * options.intensity, anim::kMaxExaggeration);
    }
  };
  bool begun = false, cut = false;
  const auto begin = [&] {
    begun = true;
    turn.bot_ms = base::msSince(start);
    if (!listener.started(turn)) turn.stopped = true;
  };
  // The text that fits beside what the reply holds already (cut at a character boundary).
  const auto fitting = [&](std::string_view text, size_t held) {
    const size_t room = options.reply_bytes > held ? options.reply_bytes - held : 0;
    if (text.size() <= room) return std::string(text);
    cut = true;
    return std::string(base::utf8::cut(text, room));
  };

  // A streamed reply is spoken sentence by sentence while the rest is still coming.
  dialog::SentenceSink on_sentence;
  if (c.streams_) {
    on_sentence = [&](std::string_view sentence, const std::optional<dialog::Mood>& mood) {
      if (speaker.over() || cut) return;
      const std::string s = fitting(sentence, turn.reply.empty() ? 0 : turn.reply.size() + 1);
      if (s.empty()) return;
      if (!begun) {
        takeMood(mood);
        turn.reply = s;
        begin();
      } else {
        turn.reply += " " + s;
        if (!listener.sentence(s, turn)) turn.stopped = true;
      }
      speaker.speak(s);
    };
  }
  const dialog::Reply reply = c.responder_->reply(line, on_sentence);
  if (!begun) {
    turn.reply = fitting(reply.text.empty() ? "Hmm." : reply.text, 0);
    takeMood(reply.mood);
    begin();
  }
  for (const std::string& n : reply.notices)
    report(n);
  if (cut) report("a reply was cut to its first " + std::to_string(options.reply_bytes) + " bytes");
  if (speaker.pieces() == 0 && !speaker.over()) {
    if (options.by_sentence) {
      for (const std::string& s : dialog::sentences(turn.reply))
        if (!speaker.speak(s)) break;
    } else {
      speaker.speak(turn.reply);
    }
  }
  if (speaker.failed) return *speaker.failed;
  turn.ready_ms = base::msSince(start);
  return turn;
}

}  // namespace toon::talk
