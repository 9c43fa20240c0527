// A turn on an animator's clock: the animator for a face's sets, the speech track placed where its
// audio starts, and the reply's mood over it. Every output (the window, a take, serve's frames)
// places speech through these.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>

#include "toon/anim/animator.h"
#include "toon/fap/expression.h"
#include "toon/fap/expression_sets.h"

namespace toon::talk {

// An animator for a face's sets: the viseme sets × `articulation` (anim::articulated: 0.6 subtle,
// 1 the sets as made, up to 1.5 broader), idle on, no speech yet.
anim::Animator animatorFor(const fap::ExpressionSets& sets, float articulation = 1.0f);

// Shows `mood` (joy … surprise; neutral or nullopt: none) at `intensity` (0..1.5, × the emotion
// set) from `start` to `end` seconds on the animator's clock.
void setMood(anim::Animator& animator, const fap::ExpressionSets& sets,
             std::optional<fap::Expression> mood, float intensity, double start, double end);

// A reply's mood over its speech from `start` to `end` seconds: at least 0.3 where there is one
// (a mood is seen), held a second after the speech ends.
void setTurnMood(anim::Animator& animator, const fap::ExpressionSets& sets,
                 std::optional<fap::Expression> mood, float intensity, double start, double end);

// A turn's speech on the clock: `track` (seconds from the turn's first sample, `seconds` long)
// from `start` on, with the turn's mood over it (setTurnMood).
void stageTurn(anim::Animator& animator, const fap::ExpressionSets& sets,
               const fap::VisemeTrack& track, double seconds, std::optional<fap::Expression> mood,
               float intensity, double start);

}  // namespace toon::talk
