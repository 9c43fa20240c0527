// toonface bench speech: espeak-ng's speed as a multiple of real time, the latency from text to
// the first audio sample and to the first mouth frame, and how far viseme onsets fall from the
// phoneme events they belong to.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bench.h"
#include "scene_arg.h"
#include "toon/face/deform.h"
#include "toon/lipsync/phoneme_visemes.h"
#include "toon/talk/spoken.h"
#include "toon/talk/staging.h"

namespace toon::cli {
namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

constexpr const char* kPassage =
    "The quick brown fox jumps over the lazy dog. A talking face needs a voice, a mouth and good "
    "timing: when the sound says papa, the lips must close before the p. Visemes are the shapes "
    "of the mouth that we can see, and there are fifteen of them in the MPEG-4 standard. ";

// The time nearest `event` (within 150 ms) at which viseme v's weight rises through half, or NaN
// where it does not (the shape was there already).
double onset(const fap::VisemeTrack& track, fap::Viseme v, double event) {
  anim::VisemeSets unit{};
  fap::setValue(unit[static_cast<size_t>(v)], fap::Fap::open_jaw, 1000);
  auto weight = [&](double t) {
    return fap::value(anim::speechFrame(track, unit, t), fap::Fap::open_jaw);
  };
  double best = std::nan("");
  bool below = weight(event - 0.15) < 500;
  for (double t = event - 0.15; t < event + 0.15; t += 0.0005) {
    const bool now_below = weight(t) < 500;
    if (below && !now_below && (std::isnan(best) || std::fabs(t - event) < std::fabs(best - event)))
      best = t;
    below = now_below;
  }
  return best;
}

}  // namespace

int benchSpeech(Args& args) {
  const SceneArgs scene_args = takeSceneArgs(args);
  const std::string voice_name = args.option("--voice").value_or("en-us");
  if (!args.finish()) return 2;
  std::optional<app::Scene> scene = loadSceneOrSay(scene_args);
  if (!scene) return 1;
  speech::VoiceOptions options;
  options.voice = voice_name;
  talk::EspeakVoice voice(options);
  // Warm up: espeak loads its voice and dictionary on first use.
  if (auto w = talk::speak(voice, "warm up"); !w) {
    std::fprintf(stderr, "%s\n", w.error().text().c_str());
    return 1;
  }
  BenchReport report("speech");
  report.line("bench speech: espeak-ng, voice %s\n", voice_name.c_str());

  // 1. Speed: a long text, audio seconds per second of synthesis.
  std::string text;
  for (int i = 0; i < 40; ++i)
    text += kPassage;
  double best = 1e300, audio_s = 0;
  for (int run = 0; run < 3; ++run) {
    const auto a = Clock::now();
    auto s = talk::speak(voice, text);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - a).count());
    audio_s = s.value().utterance.seconds();
  }
  report.figure("synthesis_x_real_time", audio_s / best);
  report.line(
      "  synthesis: %.1f s of speech (%zu words) in %.3f s: %.0f x real time (best of 3,\n"
      "             phonemes and viseme track included)\n",
      audio_s, static_cast<size_t>(std::count(text.begin(), text.end(), ' ')), best,
      audio_s / best);

  // 2. Latency: text in → first audio sample out of espeak; → the first mouth frame (the track
  // made and the first frame deformed).
  std::vector<double> first_audio, first_mouth;
  face::Pose pose = face::restPose(scene->rig);
  for (const char* sentence : {"Hello!", "How are you today?", "I like to talk about faces.",
                               "My name is Pip, and I am a cartoon face made of feature points."}) {
    for (int run = 0; run < 5; ++run) {
      const auto a = Clock::now();
      Clock::time_point audio_at{};
      auto s = talk::speak(voice, sentence, {}, [&](std::span<const int16_t> pcm, auto) {
        if (audio_at == Clock::time_point{} && !pcm.empty()) audio_at = Clock::now();
        return true;
      });
      anim::Animator animator = talk::animatorFor(scene->sets);
      animator.speech = s.value().track;
      face::deform(scene->rig, anim::frameAt(animator, 0.0), pose);
      const auto b = Clock::now();
      first_audio.push_back(ms(audio_at - a));
      first_mouth.push_back(ms(b - a));
    }
  }
  report.figure("first_audio_median_ms", percentile(first_audio, 0.5));
  report.figure("first_mouth_median_ms", percentile(first_mouth, 0.5));
  report.line(
      "  latency (20 short sentences): first audio sample median %.2f ms, max %.2f ms;\n"
      "           first mouth frame median %.2f ms, max %.2f ms\n",
      percentile(first_audio, 0.5), percentile(first_audio, 1.0), percentile(first_mouth, 0.5),
      percentile(first_mouth, 1.0));

  // 3. Sync: each shaped phoneme's viseme onset (its weight reaching half) minus its event.
  // Negative: the mouth leads the sound. Stops close before their event by design; they are
  // measured against the closure start (event − closure) as well.
  auto spoken = talk::speak(voice, text.substr(0, 4 * std::string(kPassage).size()));
  const speech::Utterance& u = spoken.value().utterance;
  const std::vector<lipsync::TimedPhoneme> ph = talk::timedPhonemes(u);
  std::vector<double> offsets, stop_offsets;
  fap::Viseme previous = fap::Viseme::sil;
  for (const lipsync::TimedPhoneme& p : ph) {
    const lipsync::PhonemeViseme m = lipsync::phonemeViseme(u.language, p.name);
    if (m.kind != lipsync::PhonemeKind::shape) {
      if (m.kind == lipsync::PhonemeKind::pause) previous = fap::Viseme::sil;
      continue;
    }
    if (m.first != previous && m.weight >= 0.99f) {
      const double o = onset(spoken.value().track, m.first, p.time);
      if (!std::isnan(o)) (m.stop ? stop_offsets : offsets).push_back(1000 * (o - p.time));
    }
    previous = m.second != fap::Viseme::sil ? m.second : m.first;
  }
  auto onsets = [&report](const char* what, const std::vector<double>& v) {
    size_t within = 0, itu = 0;
    for (double x : v) {
      within += std::fabs(x) <= 20.0;
      itu += x <= 45.0 && x >= -125.0;
    }
    report.figure(figureKey(std::string(what) + " median ms"), percentile(v, 0.5));
    report.line(
        "  %s: %zu onsets, median %+.1f ms, 5-95%% [%+.1f, %+.1f] ms, within ±20 ms "
        "%.0f%%, inside ITU-R BT.1359 (+45/-125) %.0f%%\n",
        what, v.size(), percentile(v, 0.5), percentile(v, 0.05), percentile(v, 0.95),
        v.empty() ? 0.0 : 100.0 * static_cast<double>(within) / static_cast<double>(v.size()),
        v.empty() ? 0.0 : 100.0 * static_cast<double>(itu) / static_cast<double>(v.size()));
  };
  onsets("sync, vowels and continuants", offsets);
  onsets("sync, stops (closure before the burst)", stop_offsets);
  return 0;
}

}  // namespace toon::cli
