// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/talk/staging.h"

#include <algorithm>

#include "toon/talk/spoken.h"

namespace toon::talk {

anim::Animator animatorFor(const fap::ExpressionSets& sets, float articulation) {
  anim::Animator a;
  a.visemes = anim::articulated(sets.visemes, articulation);
  a.idle_on = true;
  return a;
}

void setMood(anim::Animator& animator, const fap::ExpressionSets& sets,
             std::optional<fap::Expression> mood, float intensity, double start, double end) {
  if (!mood || *mood == fap::Expression::neutral) {
    animator.mood_on = false;
    return;
  }
  animator.mood_on = true;
  animator.mood.expression = sets.emotions[static_cast<size_t>(*mood)];
  animator.mood.intensity = intensity;
  animator.mood.start = start;
  animator.mood.end = end;
}

void setTurnMood(anim::Animator& animator, const fap::ExpressionSets& sets,
                 std::optional<fap::Expression> mood, float intensity, double start, double end) {
  setMood(animator, sets, mood, mood ? std::max(intensity, 0.3f) : 0.0f, start, end + 1.0);
}

void stageTurn(anim::Animator& animator, const fap::ExpressionSets& sets,
               const fap::VisemeTrack& track, double seconds, std::optional<fap::Expression> mood,
               float intensity, double start) {
  animator.speech = shifted(track, start);
  setTurnMood(animator, sets, mood, intensity, start, start + seconds);
}

}  // namespace toon::talk
