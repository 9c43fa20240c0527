// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/talk.h"

#include "toon/app/player.h"

namespace toon::app {

std::vector<lipsync::TimedPhoneme> timedPhonemes(const speech::Utterance& u) {
  std::vector<lipsync::TimedPhoneme> out;
  out.reserve(u.phonemes.size());
  for (const speech::PhonemeEvent& p : u.phonemes)
    out.push_back({p.name, static_cast<double>(p.sample) / u.sample_rate});
  return out;
}

fap::Result<Spoken> speak(std::string_view text, const speech::VoiceOptions& voice,
                          const lipsync::CoarticulationOptions& coarticulation,
                          const speech::ChunkSink& sink) {
  auto u = speech::synthesize(text, voice, sink);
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
  for (fap::VisemeKey k : piece.keys) {
    k.time += seconds;
    // A sentence's first key anticipates its start (35 ms before its first sample), which lies
    // inside the sentence before: the keys must stay in increasing time (sampling searches them).
    if (!track.keys.empty() && k.time <= track.keys.back().time) continue;
    track.keys.push_back(k);
  }
}

audio::Pcm pcm(const speech::Utterance& u) {
  return audio::Pcm{u.sample_rate, 1, u.pcm};
}

anim::AudioClock audioClock(const audio::Output& output) {
  const audio::Output* o = &output;
  return anim::AudioClock([o] { return o->framesConsumed(); }, [o] { return o->latencyFrames(); },
                          output.sampleRate());
}

anim::Animator animatorFor(const Scene& scene, float articulation) {
  anim::Animator a;
  a.visemes = anim::articulated(scene.sets.visemes, articulation);
  a.idle_on = true;
  return a;
}

void setMood(anim::Animator& animator, const Scene& scene, std::optional<fap::Expression> mood,
             float intensity, double start, double end) {
  if (!mood || *mood == fap::Expression::neutral) {
    animator.mood_on = false;
    return;
  }
  animator.mood_on = true;
  animator.mood.expression = scene.sets.emotions[static_cast<size_t>(*mood)];
  animator.mood.intensity = intensity;
  animator.mood.start = start;
  animator.mood.end = end;
}

fap::Status sayInWindow(const Scene& scene, anim::Animator animator, const Spoken& spoken,
                        std::optional<fap::Expression> mood, float intensity, bool null_audio,
                        const std::function<void(const std::string&)>& notice) {
  const speech::Utterance& u = spoken.utterance;
  std::string audio_notice;
  std::unique_ptr<audio::Output> output =
      audio::Output::open(u.sample_rate, audio_notice, null_audio);
  if (!audio_notice.empty()) notice(audio_notice);
  // The device's position is the clock: the speech starts where its samples were queued.
  const double start = static_cast<double>(output->enqueue(u.pcm)) / u.sample_rate;
  animator.speech = shifted(spoken.track, start);
  setMood(animator, scene, mood, intensity, start, start + u.seconds());
  const anim::AudioClock clock = audioClock(*output);
  WindowJob job;
  job.title = "toonface say";
  job.duration = start + u.seconds() + 0.6;
  // A device that vanishes mid-speech: said once, and the speech goes on in the null sink.
  job.each_frame = [&] {
    if (const std::string n = output->takeNotice(); !n.empty()) notice(n);
  };
  return playInWindow(
      scene, [&animator](double t) { return anim::frameAt(animator, t); }, clock, job);
}

}  // namespace toon::app
