// The jaw turns about its hinge for open_jaw: the chin stays round, FP 2.1 drops by the FAP's
// amount, the weights that share the turn out are smooth, the lower teeth and tongue follow.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "face_test_util.h"
#include "jaw_outline.h"
#include "toon/face/feature_triangles.h"

using namespace toon;
using namespace toon::face;
using fap::Fap;
using test::bundledFaces;
using test::frameWith;
using test::vertexAt;

namespace {

// The rig vertex of an object nearest a point.
size_t nearest(const ObjectRig& o, glm::vec3 p) {
  size_t best = 0;
  for (size_t i = 1; i < o.rest.size(); ++i) {
    if (glm::length(o.rest[i] - p) < glm::length(o.rest[best] - p)) best = i;
  }
  return best;
}

}  // namespace

TEST_CASE("open_jaw: FP 2.1 drops by exactly value × MNS, turning back, never sideways") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    const size_t chin = rigPointIndex({2, 1});
    const size_t skin = test::objectOf(lf.face, ObjectKind::skin);
    const std::optional<size_t> v = vertexAt(lf.rig.objects[skin], lf.rig.points[chin]);
    REQUIRE(v.has_value());
    Pose fast = restPose(lf.rig), slow = restPose(lf.rig);
    for (int32_t value : {1, 60, 300, 1024, 2000}) {
      INFO(value);
      const fap::Frame f = frameWith({{Fap::open_jaw, value}});
      const float drop = static_cast<float>(value * lf.rig.units.mns0 / 1024);
      const glm::vec3 d = featureDisplacements(lf.rig, f)[chin];
      CHECK(std::fabs(d.y + drop) < 1e-6f);
      CHECK(d.x == 0.0f);
      CHECK(d.z < 0.0f);  // the chin swings back on its arc
      deform(lf.rig, f, fast, false);
      deformReference(lf.rig, f, slow);
      CHECK(glm::length(fast.positions[skin][*v] - lf.rig.points[chin] - d) < 1e-6f);
      CHECK(glm::length(slow.positions[skin][*v] - lf.rig.points[chin] - d) < 1e-6f);
    }
  }
}

TEST_CASE("open_jaw: the chin stays round, face on and turned 30°") {
  // The outline's angle at its lowest point (180° for a flat bottom; the neutral chins give
  // 153–175°). The old rule (open_jaw carried through the triangles, the outline by the distance
  // fade) made a point there: at open_jaw 300 / 600 / 1000, face on, pip 138 / 123 / 107°, olli
  // 146 / 135 / 112°, bo 155 / 134 / 111° (turned 30°: 125–154°). The turn keeps it within a few
  // degrees of the rest at 300 and 600, 12° at most at 1000.
  for (const auto& lf : bundledFaces()) {
    const size_t skin = test::objectOf(lf.face, ObjectKind::skin);
    Pose pose = restPose(lf.rig);
    for (float yaw : {0.0f, 30.0f}) {
      const float rest = test::chinAngle(lf.rig, lf.rig.objects[skin].rest, yaw);
      for (int32_t value : {300, 600, 1000}) {
        deform(lf.rig, frameWith({{Fap::open_jaw, value}}), pose, false);
        const float open = test::chinAngle(lf.rig, pose.positions[skin], yaw);
        MESSAGE(lf.name << " yaw " << yaw << " open_jaw " << value << ": chin angle " << open
                        << "° (rest " << rest << "°)");
        CHECK(open > rest - 15.0f);
      }
    }
  }
}

TEST_CASE("jawWeight: smooth over every mesh but at the lips' slit and the mouth corners") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    const glm::vec3 corner_l = lf.rig.points[rigPointIndex({8, 3})];
    const glm::vec3 corner_r = lf.rig.points[rigPointIndex({8, 4})];
    const auto mw0 = static_cast<float>(lf.rig.units.mw0);
    for (const ObjectRig& o : lf.rig.objects) {
      if (o.jaw.empty()) continue;
      const std::string name = lf.face.objects[static_cast<size_t>(o.object)].name;
      INFO(name);
      // The largest step along an edge whose middle lies farther than 0.3 and 0.6 MW0 from both
      // mouth corners: about a corner the weight turns from 1 to 0 over a 90° fan, so its steps
      // grow as the edge's length over its distance from the corner (0.27–0.34 and 0.19–0.21 on
      // the bundled faces, whose skin edges are 3–5 mm long there).
      float near = 0, far = 0;
      glm::vec3 at(0), far_at(0);
      for (size_t t = 0; t + 2 < o.indices.size(); t += 3) {
        for (int e = 0; e < 3; ++e) {
          const uint32_t a = o.indices[t + static_cast<size_t>(e)];
          const uint32_t b = o.indices[t + static_cast<size_t>((e + 1) % 3)];
          const glm::vec3 m = 0.5f * (o.rest[a] + o.rest[b]);
          const float from_corner = std::min(glm::length(m - corner_l), glm::length(m - corner_r));
          if (from_corner < 0.3f * mw0) continue;
          // An edge across the mouth line between the corners crosses the slit: all or nothing.
          const bool below_a = belowMouthLine(lf.rig, lf.rig.projection(o.rest[a]));
          const bool below_b = belowMouthLine(lf.rig, lf.rig.projection(o.rest[b]));
          const float span = std::fabs(corner_l.x - corner_r.x) / 2;
          if (below_a != below_b && std::fabs(m.x) < span) continue;
          const float step = std::fabs(o.jaw[a] - o.jaw[b]);
          if (step > near) {
            near = step;
            at = m;
          }
          if (from_corner >= 0.6f * mw0 && step > far) {
            far = step;
            far_at = m;
          }
        }
      }
      MESSAGE(lf.name << " " << name << ": largest jaw weight step along an edge " << near
                      << " (at " << at.x << " " << at.y << " " << at.z
                      << "), farther than 0.6 MW0 from the corners " << far << " (at " << far_at.x
                      << " " << far_at.y << " " << far_at.z << ")");
      CHECK(near < 0.4f);
      CHECK(far < 0.25f);
    }
    // The chin and the lower lip whole, the upper lip and what is above the mouth not at all.
    CHECK(lf.rig.jaw_point_weight[rigPointIndex({2, 1})] == 1.0f);
    CHECK(lf.rig.jaw_point_weight[rigPointIndex({2, 3})] == 1.0f);
    CHECK(lf.rig.jaw_point_weight[rigPointIndex({8, 2})] == 1.0f);
    CHECK(lf.rig.jaw_point_weight[rigPointIndex({2, 2})] == 0.0f);
    CHECK(lf.rig.jaw_point_weight[rigPointIndex({8, 1})] == 0.0f);
    CHECK(lf.rig.jaw_point_weight[rigPointIndex({9, 15})] == 0.0f);
    CHECK(lf.rig.jaw_point_weight[rigPointIndex({5, 1})] < 0.1f);  // the cheek
  }
}

TEST_CASE("open_jaw: the lower teeth and the tongue turn with the chin") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    const size_t skin = test::objectOf(lf.face, ObjectKind::skin);
    const size_t lip = test::objectOf(lf.face, ObjectKind::lip_lower);
    const ObjectRig& s = lf.rig.objects[skin];
    const ObjectRig& l = lf.rig.objects[lip];
    const size_t c = nearest(s, lf.rig.points[rigPointIndex({2, 1})]);
    const size_t m = nearest(l, lf.rig.points[rigPointIndex({2, 3})]);
    Pose pose = restPose(lf.rig);
    deform(lf.rig, frameWith({{Fap::open_jaw, 700}}), pose, false);
    const float drop = static_cast<float>(700 * lf.rig.units.mns0 / 1024);
    for (ObjectKind kind : {ObjectKind::teeth_lower, ObjectKind::tongue}) {
      const size_t o = test::objectOf(lf.face, kind);
      const ObjectRig& r = lf.rig.objects[o];
      float worst = 0, moved = 0;
      for (size_t i = 0; i < r.rest.size(); ++i) {
        // A rigid motion with the chin and the lower lip keeps the distances to both.
        const glm::vec3 p = pose.positions[o][i];
        worst = std::max(worst, std::fabs(glm::length(p - pose.positions[skin][c]) -
                                          glm::length(r.rest[i] - s.rest[c])));
        worst = std::max(worst, std::fabs(glm::length(p - pose.positions[lip][m]) -
                                          glm::length(r.rest[i] - l.rest[m])));
        moved += (r.rest[i].y - p.y) / static_cast<float>(r.rest.size());
      }
      CHECK(worst < 2e-6f);
      CHECK(moved > 0.3f * drop);  // down about as the chin
      CHECK(moved < 2 * drop);
    }
  }
}

TEST_CASE("open_jaw 0..1500 in steps of 10: every step moves the face about as the last") {
  for (const auto& lf : bundledFaces()) {
    INFO(lf.name);
    Pose a = restPose(lf.rig), b = restPose(lf.rig);
    const float step = static_cast<float>(10 * lf.rig.units.mns0 / 1024);
    float last = 0, worst = 0;
    for (int32_t v = 0; v + 10 <= 1500; v += 10) {
      deform(lf.rig, frameWith({{Fap::open_jaw, v}}), a, false);
      deform(lf.rig, frameWith({{Fap::open_jaw, v + 10}}), b, false);
      float moved = 0;
      for (size_t o = 0; o < a.positions.size(); ++o)
        for (size_t i = 0; i < a.positions[o].size(); ++i)
          moved = std::max(moved, glm::length(b.positions[o][i] - a.positions[o][i]));
      INFO(v);
      CHECK(moved > 0.5f * step);
      if (v > 0) CHECK(moved < 1.1f * last);  // no pop: the arc steepens slowly
      last = moved;
      worst = std::max(worst, moved);
    }
    // The chin's arc turns from 45° towards the horizontal as it drops: its path grows faster
    // than its drop, and vertices farther forward of the hinge move farther.
    MESSAGE(lf.name << ": the largest move of a step of 10 is " << worst / step << " × the drop");
    CHECK(worst < 4 * step);
  }
}
