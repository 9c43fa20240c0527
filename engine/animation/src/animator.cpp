// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/anim/animator.h"

namespace toon::anim {

fap::Frame sample(const Source& source, double seconds) {
  struct Visit {
    double t;
    fap::Frame operator()(const std::monostate&) const { return {}; }
    fap::Frame operator()(const fap::Frame& f) const { return f; }
    fap::Frame operator()(const Animation& a) const { return sample(a, t); }
    fap::Frame operator()(const fap::Stream& s) const { return sample(s, t); }
  };
  return std::visit(Visit{seconds}, source);
}

double duration(const Source& source) {
  if (const auto* a = std::get_if<Animation>(&source)) return a->duration;
  if (const auto* s = std::get_if<fap::Stream>(&source)) return fap::duration(*s);
  return 0.0;
}

fap::Frame frameAt(const Animator& a, double seconds) {
  const fap::Frame base = sample(a.base, seconds - a.base_start);
  const bool speaking = !a.speech.keys.empty() && seconds >= a.speech.keys.front().time &&
                        seconds <= a.speech.keys.back().time;
  fap::Frame speech;
  if (speaking) speech = speechFrame(a.speech, a.visemes, seconds);
  const float mood_weight = a.mood_on ? moodWeight(a.mood, seconds) : 0.0f;
  const fap::Frame idle = a.idle_on ? idleFrame(a.idle, seconds) : fap::Frame{};
  return blend(base, speaking ? &speech : nullptr, a.mood.expression, mood_weight, idle);
}

}  // namespace toon::anim
