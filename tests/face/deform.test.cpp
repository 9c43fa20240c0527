// Properties of the deformation over every bundled face.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/deform.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "face_test_util.h"
#include "toon/face/feature_triangles.h"

using namespace toon;
using namespace toon::face;
using fap::Fap;
using test::bundledFaces;
using test::frameWith;
using test::vertexAt;

TEST_CASE("featureTriangles: no triangle folds over in any bundled face's projection") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    for (auto set : {upperFaceTriangles(), lowerFaceTriangles()}) {
      for (const FeatureTriangle& t : set) {
        const glm::vec2 a = lf.rig.projection(lf.rig.points[rigPointIndex(t[0])]);
        const glm::vec2 b = lf.rig.projection(lf.rig.points[rigPointIndex(t[1])]);
        const glm::vec2 c = lf.rig.projection(lf.rig.points[rigPointIndex(t[2])]);
        const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        INFO(fap::featurePointName(t[0])
             << " " << fap::featurePointName(t[1]) << " " << fap::featurePointName(t[2]));
        CHECK(area > 0.0f);
      }
    }
  }
}

TEST_CASE("deform: the zero frame gives back the neutral mesh exactly") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    Pose pose = restPose(lf.rig);
    for (auto& obj : pose.positions) {
      for (auto& p : obj)
        p += glm::vec3(1.0f);  // spoil it first
    }
    deform(lf.rig, fap::Frame{}, pose);
    for (size_t o = 0; o < lf.rig.objects.size(); ++o) {
      CHECK(pose.positions[o] == lf.rig.objects[o].rest);
      for (size_t i = 0; i < pose.normals[o].size(); ++i) {
        REQUIRE(glm::length(pose.normals[o][i] - lf.rig.objects[o].rest_normals[i]) < 1e-6f);
      }
    }
  }
}

TEST_CASE(
    "featureDisplacements: each translation FAP moves its point by value × FAPU along its axis") {
  for (const auto& lf : bundledFaces()) {
    for (const fap::FapInfo& info : fap::fapTable()) {
      // open_jaw turns the jaw: its point drops by the amount on an arc (jaw.test.cpp).
      if (info.motion != fap::Motion::translation || info.fap == Fap::open_jaw) continue;
      fap::Frame f;
      fap::setValue(f, info.fap, 300);
      const auto d = featureDisplacements(lf.rig, f);
      const double unit = fap::unitSize(lf.rig.units, info.unit);
      const glm::vec3 want =
          static_cast<float>(300 * unit) * glm::vec3(info.axis[0], info.axis[1], info.axis[2]);
      INFO(info.name);
      CHECK(glm::length(d[rigPointIndex(info.point)] - want) < 1e-9f);
    }
  }
}

TEST_CASE("deform: a vertex on a FAP's feature point moves exactly as the point") {
  for (const auto& lf : bundledFaces()) {
    int checked = 0;
    for (const fap::FapInfo& info : fap::fapTable()) {
      if (info.motion != fap::Motion::translation) continue;
      const size_t p = rigPointIndex(info.point);
      const int owner = lf.face.point_object[p];
      if (owner < 0) continue;
      const ObjectRig& o = lf.rig.objects[static_cast<size_t>(owner)];
      const std::optional<size_t> v = vertexAt(o, lf.rig.points[p]);
      if (!v) continue;
      fap::Frame f;
      fap::setValue(f, info.fap, 250);
      Pose pose = restPose(lf.rig);
      deform(lf.rig, f, pose);
      const glm::vec3 moved = pose.positions[static_cast<size_t>(owner)][*v] - o.rest[*v];
      const glm::vec3 want = featureDisplacements(lf.rig, f)[p];
      INFO(lf.name << " " << info.name);
      if (o.motion == ObjectMotion::eyelid) {
        CHECK(std::fabs(moved.y - want.y) < 1e-6f);  // lids move on their sphere: height exact
      } else {
        CHECK(glm::length(moved - want) < 1e-6f);
      }
      ++checked;
    }
    CHECK(checked >= 40);
  }
}

TEST_CASE(
    "deform: displacement is linear in the value of a translation FAP (not open_jaw: a turn)") {
  for (const auto& lf : bundledFaces()) {
    for (Fap fap_id :
         {Fap::thrust_jaw, Fap::shift_jaw, Fap::raise_l_o_eyebrow, Fap::stretch_r_cornerlip_o,
          Fap::lift_l_cheek, Fap::raise_nose, Fap::pull_r_ear}) {
      Pose one = restPose(lf.rig), two = restPose(lf.rig);
      deform(lf.rig, frameWith({{fap_id, 200}}), one, false);
      deform(lf.rig, frameWith({{fap_id, 400}}), two, false);
      for (size_t o = 0; o < lf.rig.objects.size(); ++o) {
        if (lf.rig.objects[o].motion == ObjectMotion::eyelid) continue;
        for (size_t i = 0; i < one.positions[o].size(); ++i) {
          const glm::vec3 rest = lf.rig.objects[o].rest[i];
          REQUIRE(glm::length((two.positions[o][i] - rest) - 2.0f * (one.positions[o][i] - rest)) <
                  1e-6f);
        }
      }
    }
  }
}

// The object on the other side of the face (eye.L ↔ eye.R, …); the object itself where it is one.
ObjectKind mirrorKind(ObjectKind k) {
  switch (k) {
    case ObjectKind::eyeball_l:
      return ObjectKind::eyeball_r;
    case ObjectKind::eyeball_r:
      return ObjectKind::eyeball_l;
    case ObjectKind::lid_upper_l:
      return ObjectKind::lid_upper_r;
    case ObjectKind::lid_upper_r:
      return ObjectKind::lid_upper_l;
    case ObjectKind::lid_lower_l:
      return ObjectKind::lid_lower_r;
    case ObjectKind::lid_lower_r:
      return ObjectKind::lid_lower_l;
    case ObjectKind::brow_l:
      return ObjectKind::brow_r;
    case ObjectKind::brow_r:
      return ObjectKind::brow_l;
    case ObjectKind::ear_l:
      return ObjectKind::ear_r;
    case ObjectKind::ear_r:
      return ObjectKind::ear_l;
    default:
      return k;
  }
}

TEST_CASE("deform: left and right FAPs move the symmetric faces as mirror images") {
  const std::pair<Fap, Fap> pairs[] = {{Fap::stretch_l_cornerlip, Fap::stretch_r_cornerlip},
                                       {Fap::raise_l_cornerlip_o, Fap::raise_r_cornerlip_o},
                                       {Fap::raise_l_i_eyebrow, Fap::raise_r_i_eyebrow},
                                       {Fap::squeeze_l_eyebrow, Fap::squeeze_r_eyebrow},
                                       {Fap::puff_l_cheek, Fap::puff_r_cheek},
                                       {Fap::close_t_l_eyelid, Fap::close_t_r_eyelid},
                                       {Fap::stretch_l_nose, Fap::stretch_r_nose},
                                       {Fap::pull_l_ear, Fap::pull_r_ear},
                                       {Fap::yaw_l_eyeball, Fap::yaw_r_eyeball}};
  for (const auto& lf : bundledFaces()) {
    for (auto [left, right] : pairs) {
      Pose l = restPose(lf.rig), r = restPose(lf.rig);
      const bool yaw = left == Fap::yaw_l_eyeball;  // both yaws turn toward the face's left
      deform(lf.rig, frameWith({{left, 300}}), l, false);
      deform(lf.rig, frameWith({{right, yaw ? -300 : 300}}), r, false);
      INFO(lf.name << " " << fap::fapInfo(left).name);
      double worst = 0;
      size_t compared = 0;
      for (size_t o = 0; o < lf.rig.objects.size(); ++o) {
        const ObjectRig& orig = lf.rig.objects[o];
        const size_t m = test::objectOf(lf.face, mirrorKind(lf.face.objects[o].kind));
        const ObjectRig& mir = lf.rig.objects[m];
        for (size_t i = 0; i < orig.rest.size(); i += 5) {
          const glm::vec3 dl = l.positions[o][i] - orig.rest[i];
          if (glm::length(dl) < 1e-9f) continue;
          const glm::vec3 mirror(-orig.rest[i].x, orig.rest[i].y, orig.rest[i].z);
          size_t k = 0;
          for (size_t j = 1; j < mir.rest.size(); ++j) {
            if (glm::length(mir.rest[j] - mirror) < glm::length(mir.rest[k] - mirror)) k = j;
          }
          if (glm::length(mir.rest[k] - mirror) > 1e-5f) continue;
          const glm::vec3 dr = r.positions[m][k] - mir.rest[k];
          worst =
              std::max(worst, static_cast<double>(glm::length(glm::vec3(-dl.x, dl.y, dl.z) - dr)));
          ++compared;
        }
      }
      CHECK(compared >= 5);
      CHECK(worst < 2e-5);
    }
  }
}

TEST_CASE("deform: only a FAP's region moves") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    Pose pose = restPose(lf.rig);
    deform(lf.rig, frameWith({{Fap::raise_l_o_eyebrow, 400}}), pose, false);
    const float mouth = lf.rig.points[rigPointIndex({2, 2})].y;
    for (size_t o = 0; o < lf.rig.objects.size(); ++o) {
      for (size_t i = 0; i < pose.positions[o].size(); ++i) {
        const glm::vec3 rest = lf.rig.objects[o].rest[i];
        if (rest.x < -1e-4f || rest.y < mouth) REQUIRE(pose.positions[o][i] == rest);
      }
    }
    // The jaw moves nothing above the eyes.
    deform(lf.rig, frameWith({{Fap::open_jaw, 600}}), pose, false);
    const float nose = lf.rig.points[rigPointIndex({3, 5})].y;
    for (size_t o = 0; o < lf.rig.objects.size(); ++o) {
      for (size_t i = 0; i < pose.positions[o].size(); ++i) {
        if (lf.rig.objects[o].rest[i].y > nose)
          REQUIRE(pose.positions[o][i] == lf.rig.objects[o].rest[i]);
      }
    }
  }
}

TEST_CASE("deform: open_jaw opens a gap between the lips and carries the lower teeth") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    const size_t up = test::objectOf(lf.face, ObjectKind::lip_upper);
    const size_t lo = test::objectOf(lf.face, ObjectKind::lip_lower);
    const size_t teeth = test::objectOf(lf.face, ObjectKind::teeth_lower);
    Pose pose = restPose(lf.rig);
    deform(lf.rig, frameWith({{Fap::open_jaw, 512}}), pose);
    const float jaw = static_cast<float>(512 * lf.rig.units.mns0 / 1024);
    // Near the middle of the mouth: the lowest upper-lip point and the highest lower-lip point.
    const float mid_width = static_cast<float>(0.2 * lf.rig.units.mw0);
    float upper_low = 1e9f, lower_high = -1e9f, upper_low_rest = 1e9f, lower_high_rest = -1e9f;
    for (size_t i = 0; i < pose.positions[up].size(); ++i) {
      if (std::fabs(lf.rig.objects[up].rest[i].x) > mid_width) continue;
      upper_low = std::min(upper_low, pose.positions[up][i].y);
      upper_low_rest = std::min(upper_low_rest, lf.rig.objects[up].rest[i].y);
    }
    for (size_t i = 0; i < pose.positions[lo].size(); ++i) {
      if (std::fabs(lf.rig.objects[lo].rest[i].x) > mid_width) continue;
      lower_high = std::max(lower_high, pose.positions[lo][i].y);
      lower_high_rest = std::max(lower_high_rest, lf.rig.objects[lo].rest[i].y);
    }
    CHECK(upper_low_rest - lower_high_rest < 0.1f * jaw);  // closed at rest
    CHECK(upper_low - lower_high > 0.9f * jaw);            // open by about the jaw's drop
    // The teeth turn with the jaw (jaw.test.cpp): down about as far as the chin, more where they
    // lie farther forward of the hinge.
    const float teeth_drop = lf.rig.objects[teeth].rest[0].y - pose.positions[teeth][0].y;
    CHECK(teeth_drop > 0.5f * jaw);
    CHECK(teeth_drop < 2 * jaw);
  }
}

TEST_CASE("deform: an eyeball turns about its centre and keeps its shape") {
  for (const auto& lf : bundledFaces()) {
    const size_t eye = test::objectOf(lf.face, ObjectKind::eyeball_l);
    Pose pose = restPose(lf.rig);
    deform(lf.rig, frameWith({{Fap::yaw_l_eyeball, 30000}, {Fap::pitch_l_eyeball, -15000}}), pose);
    const auto& rest = lf.rig.objects[eye].rest;
    const auto& now = pose.positions[eye];
    for (size_t i = 0; i < rest.size(); i += 11) {
      for (size_t k = 0; k < rest.size(); k += 17) {
        REQUIRE(std::fabs(glm::length(now[i] - now[k]) - glm::length(rest[i] - rest[k])) < 1e-6f);
      }
    }
    // The pupil looks toward the face's left (+x) and up (pitch is positive downward).
    const glm::vec3 pupil = lf.rig.eyes[0].pupil_centre;
    size_t front = 0;
    for (size_t i = 0; i < rest.size(); ++i) {
      if (glm::length(rest[i] - pupil) < glm::length(rest[front] - pupil)) front = i;
    }
    CHECK(now[front].x > rest[front].x + 0.2f * lf.rig.eyes[0].radius);
    CHECK(now[front].y > rest[front].y + 0.1f * lf.rig.eyes[0].radius);
  }
}

TEST_CASE("deform: closed eyelids cover the pupils without passing through the eyeball") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    Pose pose = restPose(lf.rig);
    deform(lf.rig, frameWith({{Fap::close_t_l_eyelid, 1024}, {Fap::close_t_r_eyelid, 1024}}), pose);
    for (int side = 0; side < 2; ++side) {
      const EyeRig& eye = lf.rig.eyes[static_cast<size_t>(side)];
      const size_t lid =
          test::objectOf(lf.face, side == 0 ? ObjectKind::lid_upper_l : ObjectKind::lid_upper_r);
      float lowest = 1e9f;
      for (const glm::vec3& p : pose.positions[lid]) {
        REQUIRE(glm::length(p - eye.centre) >= eye.radius);
        if (p.z > eye.centre.z) lowest = std::min(lowest, p.y);
      }
      // the margin reaches the lower lid's margin, below the pupil
      CHECK(lowest < eye.pupil_centre.y - 0.3f * static_cast<float>(lf.rig.units.irisd0));
    }
  }
}

namespace {

// Whether the ray from `origin` along `dir` crosses a triangle of `o` posed at `positions`
// (Moller-Trumbore).
bool rayHits(const Object& o, const std::vector<glm::vec3>& positions, glm::vec3 origin,
             glm::vec3 dir) {
  for (size_t t = 0; t + 2 < o.indices.size(); t += 3) {
    const glm::vec3 a = positions[o.indices[t]], b = positions[o.indices[t + 1]],
                    c = positions[o.indices[t + 2]];
    const glm::vec3 e1 = b - a, e2 = c - a, h = glm::cross(dir, e2);
    const float det = glm::dot(e1, h);
    if (std::fabs(det) < 1e-12f) continue;
    const glm::vec3 s = origin - a;
    const float u = glm::dot(s, h) / det;
    if (u < 0 || u > 1) continue;
    const glm::vec3 qv = glm::cross(s, e1);
    const float v = glm::dot(dir, qv) / det;
    if (v < 0 || u + v > 1) continue;
    if (glm::dot(e2, qv) / det > 0) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("deform: blinking, the lids stay on the eyeball and, closed, cover it corner to corner") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    Pose pose = restPose(lf.rig);
    for (int32_t closure = 0; closure <= 1024; closure += 128) {
      INFO("close_t " << closure);
      // as the idle layer's blink moves them: the lower lids rise 120 for the upper lids' 1024
      const int32_t lower = 120 * closure / 1024;
      deform(lf.rig,
             frameWith({{Fap::close_t_l_eyelid, closure},
                        {Fap::close_t_r_eyelid, closure},
                        {Fap::close_b_l_eyelid, lower},
                        {Fap::close_b_r_eyelid, lower}}),
             pose);
      for (int side = 0; side < 2; ++side) {
        const EyeRig& eye = lf.rig.eyes[static_cast<size_t>(side)];
        const size_t upper =
            test::objectOf(lf.face, side == 0 ? ObjectKind::lid_upper_l : ObjectKind::lid_upper_r);
        const size_t under =
            test::objectOf(lf.face, side == 0 ? ObjectKind::lid_lower_l : ObjectKind::lid_lower_r);
        for (size_t lid : {upper, under}) {
          for (const glm::vec3& p : pose.positions[lid])
            REQUIRE(glm::length(p - eye.centre) >= eye.radius);
        }
        if (closure < 1024) continue;
        // Every direction from the eye's centre within 75 degrees of straight ahead — the
        // eyeball as far as it shows, corners included — passes through a lid.
        int open = 0;
        for (int i = -15; i <= 15; ++i) {
          for (int j = -15; j <= 15; ++j) {
            const glm::vec2 at(static_cast<float>(i) / 15, static_cast<float>(j) / 15);
            if (glm::length(at) > 1) continue;
            const float polar = 1.309f * glm::length(at), azimuth = std::atan2(at.y, at.x);
            const glm::vec3 dir(std::sin(polar) * std::cos(azimuth),
                                std::sin(polar) * std::sin(azimuth), std::cos(polar));
            if (!rayHits(lf.face.objects[upper], pose.positions[upper], eye.centre, dir) &&
                !rayHits(lf.face.objects[under], pose.positions[under], eye.centre, dir))
              ++open;
          }
        }
        CHECK(open == 0);
      }
    }
  }
}

TEST_CASE("deform: the head turns about FP 7.1") {
  for (const auto& lf : bundledFaces()) {
    Pose pose = restPose(lf.rig);
    deform(lf.rig, frameWith({{Fap::head_yaw, 20000}}), pose);
    const size_t skin = test::objectOf(lf.face, ObjectKind::skin);
    const glm::vec3 pivot = lf.rig.head_pivot;
    for (size_t i = 0; i < pose.positions[skin].size(); i += 13) {
      const glm::vec3 a = lf.rig.objects[skin].rest[i] - pivot, b = pose.positions[skin][i] - pivot;
      REQUIRE(std::fabs(glm::length(a) - glm::length(b)) < 1e-6f);
      REQUIRE(std::fabs(a.y - b.y) < 1e-6f);
    }
  }
}

TEST_CASE("deform and deformReference agree to 1e-6 on random frames") {
  std::mt19937 rng(42);
  for (const auto& lf : bundledFaces()) {
    for (int trial = 0; trial < 6; ++trial) {
      fap::Frame f;
      for (size_t i = 2; i < fap::kFapCount; ++i) {
        const bool angle = fap::fapTable()[i].unit == fap::Fapu::au;
        std::uniform_int_distribution<int> value(angle ? -20000 : -400, angle ? 20000 : 400);
        f.values[i] = value(rng);
        f.mask.set(i);
      }
      Pose fast = restPose(lf.rig), slow = restPose(lf.rig);
      deform(lf.rig, f, fast);
      deformReference(lf.rig, f, slow);
      for (size_t o = 0; o < fast.positions.size(); ++o) {
        for (size_t i = 0; i < fast.positions[o].size(); ++i) {
          REQUIRE(glm::length(fast.positions[o][i] - slow.positions[o][i]) < 1e-6f);
        }
      }
    }
  }
}
