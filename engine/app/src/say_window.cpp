// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/say_window.h"

#include "toon/app/player.h"
#include "toon/talk/staging.h"

namespace toon::app {

anim::AudioClock audioClock(const audio::Output& output) {
  const audio::Output* o = &output;
  return anim::AudioClock([o] { return o->framesConsumed(); }, [o] { return o->latencyFrames(); },
                          output.sampleRate());
}

base::Status sayInWindow(const Scene& scene, anim::Animator animator, const talk::Spoken& spoken,
                         std::optional<fap::Expression> mood, float intensity, bool null_audio,
                         const std::function<void(const std::string&)>& notice) {
  const speech::Utterance& u = spoken.utterance;
  std::string audio_notice;
  std::unique_ptr<audio::Output> output =
      audio::Output::open(u.sample_rate, audio_notice, null_audio);
  if (!audio_notice.empty()) notice(audio_notice);
  // The device's position is the clock: the speech starts where its samples were queued.
  const double start = static_cast<double>(output->enqueue(u.pcm)) / u.sample_rate;
  animator.speech = talk::shifted(spoken.track, start);
  talk::setMood(animator, scene.sets, mood, intensity, start, start + u.seconds());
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
