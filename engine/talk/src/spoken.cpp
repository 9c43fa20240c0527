// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/talk/spoken.h"

namespace toon::talk {

std::vector<lipsync::TimedPhoneme> timedPhonemes(const speech::Utterance& u) {
  std::vector<lipsync::TimedPhoneme> out;
  out.reserve(u.phonemes.size());
  for (const speech::PhonemeEvent& p : u.phonemes)
    out.push_back({p.name, static_cast<double>(p.sample) / u.sample_rate});
  return out;
}

base::Result<Spoken> speak(Voice& voice, std::string_view text,
                           const lipsync::CoarticulationOptions& coarticulation,
                           const speech::ChunkSink& sink) {
  auto u = voice.speak(text, sink);
  if (!u) return u.error();
  Spoken s;
  s.utterance = std::move(u.value());
  const std::vector<lipsync::TimedPhoneme> phonemes = timedPhonemes(s.utterance);
  s.track =
      lipsync::visemeTrack(phonemes, s.utterance.seconds(), s.utterance.language, coarticulation);
  return s;
}

fap::VisemeTrack shifted(fap::VisemeTrack track, double seconds) {
  for (fap::VisemeKey& k : track.keys)
    k.time += seconds;
  return track;
}

void appendShifted(fap::VisemeTrack& track, const fap::VisemeTrack& piece, double seconds) {
  // A sentence's first key anticipates its start (35 ms before its first sample), which lies
  // inside the sentence before: those keys are left out, so the keys stay in time order (sampling
  // searches them). Keys of the piece at one time (two phonemes at one sample) all stay, as they
  // do in a track spoken whole.
  const bool after = !track.keys.empty();
  const double last = after ? track.keys.back().time : 0.0;
  for (fap::VisemeKey k : piece.keys) {
    k.time += seconds;
    if (after && k.time <= last) continue;
    track.keys.push_back(k);
  }
}

void appendSpoken(Spoken& whole, Spoken piece) {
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

}  // namespace toon::talk
