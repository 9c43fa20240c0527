// The animator: what the face shows at a time, from the played source and the speech, mood and
// idle layers, blended by anim::blend's rules. A pure function of time; a Clock says which time.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <variant>

#include "toon/anim/animation.h"
#include "toon/anim/layers.h"
#include "toon/fap/frame.h"
#include "toon/fap/stream.h"

namespace toon::anim {

// What the base layer plays: nothing, one expression, a keyframed animation or a .fap stream.
using Source = std::variant<std::monostate, fap::Frame, Animation, fap::Stream>;

// The base layer's frame at `seconds` (neutral for nothing).
fap::Frame sample(const Source& source, double seconds);

// How long a source plays, in seconds (0 for nothing or one expression; a stream's last frame is
// shown for one frame period).
double duration(const Source& source);

struct Animator {
  Source base;
  double base_start = 0.0;  // seconds: when the base source starts playing

  fap::VisemeTrack speech;  // times on the animator's clock
  VisemeSets visemes{};

  Mood mood;  // its intensity 0 means no mood
  bool mood_on = false;

  Idle idle;
  bool idle_on = true;
};

// The frame the face shows at `seconds`: every layer sampled there and blended.
fap::Frame frameAt(const Animator& animator, double seconds);

}  // namespace toon::anim
