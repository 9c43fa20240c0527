// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/web/turn.h"
#include "toon/base/elapsed.h"

#include <algorithm>
#include <cstdio>

#include "toon/app/chat.h"
#include "toon/app/talk.h"
#include "toon/base/json_string.h"
#include "toon/base/utf8.h"
#include "toon/lipsync/coarticulation.h"
#include "toon/speech/synthesizer.h"
#include "toon/web/protocol.h"

namespace toon::web {
namespace {

using Clock = std::chrono::steady_clock;

// While espeak-ng is still speaking, the track's keys are settled this far before the last
// phoneme event known (a transition reaches 35 ms ahead, a closure 45).
constexpr double kSettleSeconds = 0.08;

std::span<const uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

// Streams one turn's FAP frames: frame k (k / fps on the turn's audio timeline) is the animator at
// `base` + k / fps on the session's clock.
class FrameSender {
 public:
  FrameSender(const Shared& shared, const anim::Animator& animator, double base, uint16_t turn,
              const Send& send, TurnFigures& figures, Clock::time_point start)
      : shared_(shared),
        animator_(animator),
        base_(base),
        turn_(turn),
        send_(send),
        figures_(figures),
        start_(start) {}

  // Sends the frames before `seconds` not sent yet; false where the connection is gone.
  bool sendUpTo(double seconds) {
    batch_.clear();
    while (static_cast<double>(next_) / shared_.fps < seconds) {
      const double t = base_ + static_cast<double>(next_) / shared_.fps;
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

  const Shared& shared_;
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

std::string replyMessage(uint16_t turn, const std::string& line, const std::string& text,
                         const std::optional<fap::Expression>& mood, float intensity) {
  char number[32];
  std::snprintf(number, sizeof number, "%.3f", static_cast<double>(intensity));
  const std::string_view name = mood ? fap::expressionInfo(*mood).name : std::string_view();
  return "{\"type\":\"reply\",\"turn\":" + std::to_string(turn) +
         ",\"you\":" + base::jsonString(line) + ",\"text\":" + base::jsonString(text) +
         ",\"mood\":" + (mood ? base::jsonString(name) : std::string("null")) +
         ",\"intensity\":" + (mood ? std::string(number) : std::string("0")) + "}";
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

}  // namespace

std::vector<std::string> spokenSentences(std::string_view text) {
  std::vector<std::string> out;
  size_t begin = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    const bool end =
        (ch == '.' || ch == '!' || ch == '?') && (i + 1 == text.size() || text[i + 1] == ' ');
    if (!end) continue;
    std::string_view s = text.substr(begin, i + 1 - begin);
    while (!s.empty() && s.front() == ' ')
      s.remove_prefix(1);
    if (!s.empty()) out.emplace_back(s);
    begin = i + 1;
  }
  std::string_view rest = text.substr(std::min(begin, text.size()));
  while (!rest.empty() && rest.front() == ' ')
    rest.remove_prefix(1);
  if (!rest.empty()) out.emplace_back(rest);
  if (out.empty()) out.emplace_back("Hmm.");
  return out;
}

Conversation openConversation(const Shared& shared) {
  Conversation c;
  c.animator = app::animatorFor(shared.scene, shared.articulation);
  c.opened = Clock::now();
  return c;
}

TurnFigures streamTurn(Shared& shared, Conversation& c, const std::string& line, const Send& send) {
  const Clock::time_point start = Clock::now();
  TurnFigures figures;
  dialog::Reply reply;
  {
    const std::lock_guard<std::mutex> lock(shared.bot_mutex);
    reply = shared.bot.respond(c.bot, line);
  }
  std::string text = reply.text.empty() ? "Hmm." : reply.text;
  std::vector<std::string> notices;
  for (const std::string& n : reply.notices)
    c.said.report(n, notices);
  if (text.size() > shared.reply_bytes) {
    text = std::string(base::utf8::cut(text, shared.reply_bytes));
    c.said.report("a reply was cut to its first " + std::to_string(shared.reply_bytes) + " bytes",
                  notices);
  }
  std::optional<fap::Expression> mood;
  float intensity = 0.0f;
  if (reply.mood) {
    mood = fap::expressionByName(reply.mood->emotion);
    intensity = std::min(reply.mood->intensity * shared.intensity, anim::kMaxExaggeration);
  }
  const uint16_t turn = ++c.turns;
  if (!send(1, bytesOf(replyMessage(turn, line, text, mood, intensity)))) return figures;
  figures.bot_ms = base::msSince(start);
  for (const std::string& n : notices)
    if (!send(1, bytesOf(noticeMessage(n)))) return figures;

  // The turn starts now on the session's clock (the idle layer goes on from turn to turn).
  const double base = std::chrono::duration<double>(start - c.opened).count();
  figures.clock_start = base;
  anim::Animator& animator = c.animator;
  animator.speech = {};
  app::setTurnMood(animator, shared.scene, mood, intensity, base, base + 1e6);
  FrameSender frames(shared, animator, base, turn, send, figures, start);

  // Sentence by sentence, as the chat speaks a streamed reply: espeak-ng (one voice for the whole
  // process) is held one sentence at a time, so a long reply does not hold up other sessions.
  fap::VisemeTrack track;  // the sentences spoken, on the turn's audio timeline
  std::vector<lipsync::TimedPhoneme> phonemes;  // the sentence's so far, from its start
  std::vector<uint8_t> bytes;
  int64_t samples = 0, sentence_start = 0;
  std::string language = shared.voice.voice;
  bool gone = false;
  const auto limit = static_cast<int64_t>(shared.speech_seconds * speech::kSampleRate);
  const speech::ChunkSink sink = [&](std::span<const int16_t> pcm,
                                     std::span<const speech::PhonemeEvent> events) {
    if (gone) return false;
    const std::span<const int16_t> kept = pcm.first(static_cast<size_t>(
        std::clamp<int64_t>(limit - samples, 0, static_cast<int64_t>(pcm.size()))));
    if (!kept.empty()) {
      bytes.clear();
      appendAudio(bytes, turn, static_cast<uint32_t>(samples), kept);
      if (figures.audio_bytes == 0) figures.first_audio_ms = base::msSince(start);
      figures.audio_bytes += static_cast<int64_t>(bytes.size());
      if (!send(2, bytes)) gone = true;
    }
    samples += static_cast<int64_t>(kept.size());
    const int64_t in_sentence = samples - sentence_start;
    for (const speech::PhonemeEvent& p : events)
      phonemes.push_back({p.name, static_cast<double>(p.sample) / speech::kSampleRate});
    // The frames whose phonemes are settled, from the track of what is known so far: a frame
    // is sampled between the keys around it, so it is settled once the key after it is.
    if (!phonemes.empty() && !gone) {
      const double offset = static_cast<double>(sentence_start) / speech::kSampleRate;
      const double known = static_cast<double>(in_sentence) / speech::kSampleRate;
      fap::VisemeTrack so_far = track;
      app::appendShifted(so_far, lipsync::visemeTrack(phonemes, known, language), offset);
      const double unsettled = offset + std::min(known, phonemes.back().time) - kSettleSeconds;
      double settled = 0;
      for (const fap::VisemeKey& k : so_far.keys)
        if (k.time < unsettled) settled = k.time;
      animator.speech = app::shifted(std::move(so_far), base);
      if (!frames.sendUpTo(settled)) gone = true;
    }
    return !gone && samples < limit;
  };
  for (const std::string& sentence : spokenSentences(text)) {
    sentence_start = samples;
    phonemes.clear();
    auto spoken = app::speak(sentence, shared.voice, {}, sink);
    if (gone) return figures;
    if (!spoken) {
      send(1, bytesOf(errorMessage("the voice failed: " + spoken.error().text())));
      return figures;
    }
    // The sentence's whole track (as chat makes it), after those before it.
    const speech::Utterance& u = spoken.value().utterance;
    language = u.language;
    app::appendShifted(track, spoken.value().track,
                       static_cast<double>(sentence_start) / speech::kSampleRate);
    if (!u.notice.empty() && c.said.first(u.notice))
      if (!send(1, bytesOf(noticeMessage(u.notice)))) return figures;
    if (samples >= limit) break;
  }
  // The mood's real end, and the rest.
  figures.seconds = static_cast<double>(samples) / speech::kSampleRate;
  animator.speech = app::shifted(track, base);
  app::setTurnMood(animator, shared.scene, mood, intensity, base, base + figures.seconds);
  if (!frames.sendUpTo(figures.seconds + kTailSeconds)) return figures;
  figures.delivered = send(1, bytesOf(endMessage(turn, figures, samples)));
  return figures;
}

}  // namespace toon::web
