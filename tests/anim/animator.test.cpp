// The animator: layers sampled at one time and blended.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/anim/animator.h"

#include <doctest/doctest.h>

using namespace toon;

namespace {

fap::Frame withValue(fap::Fap f, int32_t v) {
  fap::Frame frame;
  fap::setValue(frame, f, v);
  return frame;
}

}  // namespace

TEST_CASE("animator: the base layer alone is the source's frame, from base_start on") {
  anim::Animation a;
  a.duration = 2.0;
  a.keys = {{0.0, fap::Frame{}, ""}, {1.0, withValue(fap::Fap::open_jaw, 400), ""}};
  anim::Animator animator;
  animator.idle_on = false;
  animator.base = a;
  animator.base_start = 1.0;
  CHECK(fap::value(anim::frameAt(animator, 1.0), fap::Fap::open_jaw) == 0);
  CHECK(fap::value(anim::frameAt(animator, 2.0), fap::Fap::open_jaw) == 200);
  CHECK(fap::value(anim::frameAt(animator, 3.0), fap::Fap::open_jaw) == 400);
  CHECK(anim::duration(animator.base) == 2.0);
  CHECK(anim::duration(anim::Source{}) == 0.0);
}

TEST_CASE("animator: speech takes the lips while it lasts, the mood keeps the brows") {
  anim::Animator animator;
  animator.idle_on = false;
  animator.visemes[static_cast<size_t>(fap::Viseme::PP)] = withValue(fap::Fap::lower_t_midlip, 90);
  fap::VisemeKey on, off;
  on.time = 1.0;
  on.weight[static_cast<size_t>(fap::Viseme::PP)] = 1.0f;
  off = on;
  off.time = 2.0;
  animator.speech.keys = {on, off};
  fap::Frame frown = withValue(fap::Fap::raise_l_i_eyebrow, -200);
  fap::setValue(frown, fap::Fap::lower_t_midlip, -300);
  animator.mood = anim::Mood{frown, 1.0f, 0.0, 10.0, 0.1};
  animator.mood_on = true;
  const fap::Frame speaking = anim::frameAt(animator, 1.5);
  const fap::Frame silent = anim::frameAt(animator, 5.0);
  CHECK(fap::value(speaking, fap::Fap::raise_l_i_eyebrow) == -200);
  CHECK(fap::value(silent, fap::Fap::raise_l_i_eyebrow) == -200);
  // speech's closure, plus a third of the mood's opening while speaking; the mood's whole when not
  CHECK(fap::value(speaking, fap::Fap::lower_t_midlip) == 90 - 100);
  CHECK(fap::value(silent, fap::Fap::lower_t_midlip) == -300);
}

TEST_CASE("animator: idle motion is there unless turned off, and the same at the same time") {
  anim::Animator animator;
  double moved = 0;
  for (double t = 0; t < 10; t += 0.25) {
    const fap::Frame f = anim::frameAt(animator, t);
    CHECK(f == anim::frameAt(animator, t));
    moved += std::abs(fap::value(f, fap::Fap::head_yaw)) +
             std::abs(fap::value(f, fap::Fap::close_t_l_eyelid));
  }
  CHECK(moved > 0);
  animator.idle_on = false;
  CHECK(fap::isNeutral(anim::frameAt(animator, 3.3)));
}
