// Morph targets and the animation made from FAP frames show what deform() shows.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <string>

#include "face_test_util.h"
#include "toon/face/morph_targets.h"
#include "toon/fap/expression_sets.h"

using namespace toon;
using fap::Fap;

namespace {

fap::ExpressionSets setsOf(const std::string& face) {
  auto s = fap::readExpressionSets(std::string(TOON_SOURCE_DIR) + "/expressions/sets/" + face);
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().text()));
  return s.value();
}

// Frames that use every kind of motion: visemes named by FAP 1 with their FAPs, an emotion by
// FAP 2, unidirectional FAPs below 0, eyes, lids, pupils, tongue roll and head turns, and
// random values everywhere.
std::vector<fap::Frame> testFrames(const fap::ExpressionSets& sets) {
  std::vector<fap::Frame> frames;
  fap::Frame f = sets.visemes[10];  // aa
  f.viseme = {10, 1, 40, false};
  f.mask.set(0);
  frames.push_back(f);
  fap::Frame joy = sets.emotions[1];
  joy.expression = {1, 50, 0, 0, false, false};
  joy.mask.set(1);
  fap::setValue(joy, Fap::head_yaw, 20000);
  fap::setValue(joy, Fap::yaw_l_eyeball, -30000);
  fap::setValue(joy, Fap::close_t_l_eyelid, 600);
  fap::setValue(joy, Fap::dilate_r_pupil, 200);
  fap::setValue(joy, Fap::tongue_roll, 30000);
  frames.push_back(joy);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int32_t> value(-300, 300);
  for (int k = 0; k < 4; ++k) {
    fap::Frame r;
    for (const fap::FapInfo& info : fap::fapTable()) {
      if (info.motion == fap::Motion::high_level) continue;
      const int32_t v = value(rng);
      fap::setValue(r, info.fap, info.motion == fap::Motion::rotation ? v * 50 : v);
    }
    r.viseme = {static_cast<uint8_t>(k + 3), 0, 63, false};
    r.mask.set(0);
    frames.push_back(r);
  }
  return frames;
}

}  // namespace

// The frame without open_jaw: the jaw's turn is not linear in it, so targets sampled at one
// amplitude reproduce it only there (next test).
fap::Frame withoutOpenJaw(fap::Frame f) {
  fap::setValue(f, Fap::open_jaw, 0);
  return f;
}

TEST_CASE("morphAnimation: weights and rigid tracks reproduce deform on every bundled face") {
  for (const test::LoadedFace& lf : test::bundledFaces()) {
    CAPTURE(lf.name);
    fap::ExpressionSets sets = setsOf(lf.name);
    for (fap::Frame& f : sets.visemes)
      f = withoutOpenJaw(f);
    for (fap::Frame& f : sets.emotions)
      f = withoutOpenJaw(f);
    face::Face face = lf.face;
    face::addMorphTargets(face, lf.rig, sets, true);
    std::vector<fap::Frame> frames = testFrames(sets);
    for (fap::Frame& f : frames)
      f = withoutOpenJaw(f);
    const face::MorphAnimation a = face::morphAnimation(face, lf.rig, sets, frames, 25.0, 0.3);
    CHECK(a.frames == frames.size());
    CHECK(!a.head.rotation.empty());
    face::Pose pose = face::restPose(lf.rig);
    std::vector<std::vector<glm::vec3>> shown;
    for (size_t k = 0; k < frames.size(); ++k) {
      face::deform(lf.rig, frames[k], pose, false);
      face::animatedPose(face, lf.rig, a, k, shown);
      float worst = 0;
      std::string where;
      for (size_t o = 0; o < shown.size(); ++o) {
        for (size_t v = 0; v < shown[o].size(); ++v) {
          const float e = glm::length(shown[o][v] - pose.positions[o][v]);
          if (e > worst) {
            worst = e;
            where = face.objects[static_cast<size_t>(lf.rig.objects[o].object)].name;
          }
        }
      }
      CAPTURE(k);
      CAPTURE(where);
      CHECK(worst < 2e-6f);  // metres, on faces about 0.2 m across
    }
  }
}

TEST_CASE("morph targets: open_jaw's turn, sampled at 1024 MNS, is exact there and near it") {
  // A target is linear in its weight, the jaw's turn is not: the per-FAP open_jaw target holds
  // the turn for 1024 (one MNS0 of drop) and a weight of v / 1024 gives the chord's fraction,
  // short of the arc in between and past it beyond.
  for (const test::LoadedFace& lf : test::bundledFaces()) {
    CAPTURE(lf.name);
    const fap::ExpressionSets sets = setsOf(lf.name);
    face::Face face = lf.face;
    face::addMorphTargets(face, lf.rig, sets, true);
    face::Pose pose = face::restPose(lf.rig);
    std::vector<std::vector<glm::vec3>> shown;
    const auto mns0 = static_cast<float>(lf.rig.units.mns0);
    for (int32_t value : {128, 256, 512, 1024, 1536}) {
      CAPTURE(value);
      fap::Frame f;
      fap::setValue(f, Fap::open_jaw, value);
      const face::MorphAnimation a = face::morphAnimation(face, lf.rig, sets, {&f, 1}, 25.0, 0.04);
      face::deform(lf.rig, f, pose, false);
      face::animatedPose(face, lf.rig, a, 0, shown);
      float worst = 0;
      for (size_t o = 0; o < shown.size(); ++o)
        for (size_t v = 0; v < shown[o].size(); ++v)
          worst = std::max(worst, glm::length(shown[o][v] - pose.positions[o][v]));
      MESSAGE(lf.name << " open_jaw " << value << ": the targets' largest error " << worst / mns0
                      << " MNS0 (" << worst * 1000 << " mm)");
      // Measured: 0.03–0.11 MNS0 from 128 to 512, 0.28–0.58 at 1536 (the arc steepens).
      if (value == 1024) {
        CHECK(worst < 2e-6f);
      } else if (value < 1024) {
        CHECK(worst < 0.15f * mns0);
      } else {
        CHECK(worst < 0.7f * mns0);
      }
    }
  }
}

TEST_CASE("addMorphTargets: the 21 named targets on the meshes they move, lids and teeth too") {
  const test::LoadedFace& lf = test::bundledFaces().front();
  face::Face face = lf.face;
  face::addMorphTargets(face, lf.rig, setsOf(lf.name), false);
  auto names = [&](face::ObjectKind kind) {
    std::vector<std::string> out;
    for (const face::MorphTarget& t : face.objects[test::objectOf(face, kind)].morphs)
      out.push_back(t.name);
    return out;
  };
  const std::vector<std::string> skin = names(face::ObjectKind::skin);
  REQUIRE(skin.size() == 21);
  CHECK(skin.front() == "viseme_sil");
  CHECK(skin[10] == "viseme_aa");
  CHECK(skin[14] == "viseme_U");
  CHECK(skin.back() == "surprise");
  CHECK(face.objects[test::objectOf(face, face::ObjectKind::skin)].morphs[12].mpeg4_name == "ih");
  for (face::ObjectKind kind : {face::ObjectKind::teeth_lower, face::ObjectKind::tongue,
                                face::ObjectKind::lid_upper_l, face::ObjectKind::lip_lower}) {
    CAPTURE(static_cast<int>(kind));
    CHECK(names(kind).size() == 21);
  }
  // aa opens the jaw: the lower teeth go down with it.
  const face::Object& teeth = face.objects[test::objectOf(face, face::ObjectKind::teeth_lower)];
  CHECK(teeth.morphs[10].deltas.front().y < -0.001f);
  // The upper teeth and the hair stay (the rig does not move them).
  CHECK(names(face::ObjectKind::teeth_upper).empty());
}
