// Motion retargeting of the PDE template: onto itself, onto a scaled face, onto both bundled faces.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include "toon/expr/convert.h"
#include "toon/face/gltf_io.h"

using namespace toon;

namespace {

const std::string kTemplates = std::string(TOON_SOURCE_DIR) + "/expressions/templates/generic";

expr::CurveSet read(const std::string& name) {
  auto s = expr::readCurveSet(kTemplates + "/" + name + ".curves");
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().text()));
  return s.value();
}

face::Face loadFace(const char* name) {
  auto f = face::loadFace(std::string(TOON_SOURCE_DIR) + "/faces/models/" + name + ".glb");
  REQUIRE(f.ok());
  return std::move(f.value());
}

}  // namespace

TEST_CASE("retarget: the template onto itself gives back its own displacements") {
  const expr::CurveSet neutral = read("neutral");
  expr::PdeSolver solver;
  const expr::Surface s0 = solver.solve(neutral, 1);
  // The target: the neutral surface's own grid points, each in its patch's region group, with the
  // template's landmarks.
  expr::RetargetTarget t;
  std::vector<std::pair<int, std::pair<int, int>>> where;
  for (const expr::PatchGrid& g : s0.grids) {
    const std::string& region = neutral.patches[static_cast<size_t>(g.patch)].region;
    const bool bottom = region == "mouth_bottom" || region == "chin";
    for (int r = 1; r + 1 < g.rows; r += 2)
      for (int c = 1; c + 1 < g.cols; c += 3) {
        t.points.push_back(g.at(r, c));
        t.groups.push_back(bottom ? expr::RegionGroup::bottom : expr::RegionGroup::top);
        where.push_back({g.patch, {r, c}});
      }
  }
  for (const expr::Landmark& l : neutral.landmarks)
    t.landmarks.emplace_back(l.point,
                             neutral.curve(l.curve)->points[static_cast<size_t>(l.sample)]);
  auto r = expr::Retargeter::create(neutral, t);
  REQUIRE(r.ok());
  CHECK(r.value().scale() == doctest::Approx(1.0).epsilon(1e-9));
  for (const char* pose : {"A", "U_W", "joy"}) {
    INFO(pose);
    const expr::CurveSet e = read(pose);
    const expr::Surface s1 = solver.solve(e, 1);
    auto d = r.value().displacements(e);
    REQUIRE(d.ok());
    double worst = 0, largest = 0;
    size_t compared = 0;
    for (size_t i = 0; i < t.points.size(); ++i) {
      const auto& [patch, rc] = where[i];
      const expr::Match& m = r.value().matches()[i];
      // overlapping regions (the eyes over the mid-face) may pick either patch; compare where the
      // point matched its own patch
      if (m.patch != patch || m.blend_patch >= 0) continue;
      const glm::dvec3 own = s1.grids[static_cast<size_t>(patch)].at(rc.first, rc.second) -
                             s0.grids[static_cast<size_t>(patch)].at(rc.first, rc.second);
      worst = std::max(worst, glm::length(d.value()[i] - own));
      largest = std::max(largest, glm::length(own));
      ++compared;
    }
    CHECK(compared > t.points.size() / 2);
    CHECK(largest > 1e-3);
    CHECK(worst < 1e-6);
  }
}

TEST_CASE("retarget: a uniformly scaled face gets the same FAP lines") {
  face::Face pip = loadFace("pip");
  face::Face big = pip;
  const float k = 1.8f;
  for (face::Object& o : big.objects)
    for (glm::vec3& p : o.positions)
      p *= k;
  for (auto& p : big.points.position)
    for (float& x : p)
      x *= k;
  auto rig_a = face::buildRig(pip);
  auto rig_b = face::buildRig(big);
  REQUIRE(rig_a.ok());
  REQUIRE(rig_b.ok());
  auto a = expr::convertTemplates(kTemplates, pip, rig_a.value());
  auto b = expr::convertTemplates(kTemplates, big, rig_b.value());
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(a.value().expressions.size() == 22);
  int worst = 0, moved = 0;
  for (size_t e = 0; e < a.value().expressions.size(); ++e)
    for (size_t f = 0; f < fap::kFapCount; ++f) {
      worst = std::max(worst, std::abs(a.value().expressions[e].line.values[f] -
                                       b.value().expressions[e].line.values[f]));
      moved = std::max(moved, std::abs(a.value().expressions[e].line.values[f]));
    }
  CHECK(moved > 100);
  CHECK(worst <= 1);  // rounding
}

TEST_CASE(
    "retarget: both bundled faces get viseme lines that open the jaw for aa and close it for PP") {
  for (const char* name : {"pip", "olli"}) {
    INFO(name);
    const face::Face f = loadFace(name);
    auto rig = face::buildRig(f);
    REQUIRE(rig.ok());
    auto c = expr::convertTemplates(kTemplates, f, rig.value());
    REQUIRE(c.ok());
    const fap::ExpressionSets sets = c.value().sets();
    const auto jaw = [&](fap::Viseme v) {
      return fap::value(sets.visemes[static_cast<size_t>(v)], fap::Fap::open_jaw);
    };
    CHECK(fap::isNeutral(sets.visemes[0]));
    CHECK(jaw(fap::Viseme::aa) > 300);
    CHECK(jaw(fap::Viseme::aa) > jaw(fap::Viseme::E));
    CHECK(jaw(fap::Viseme::E) > jaw(fap::Viseme::ih));
    CHECK(jaw(fap::Viseme::PP) < 30);
    // ou rounds: the corners come in; ih spreads: they go out
    CHECK(fap::value(sets.visemes[static_cast<size_t>(fap::Viseme::ou)],
                     fap::Fap::stretch_l_cornerlip) < 0);
    CHECK(fap::value(sets.visemes[static_cast<size_t>(fap::Viseme::ih)],
                     fap::Fap::stretch_l_cornerlip) > 0);
    // joy raises the corners, sadness lowers them, surprise raises the brows
    CHECK(fap::value(sets.emotions[1], fap::Fap::raise_l_cornerlip) > 0);
    CHECK(fap::value(sets.emotions[2], fap::Fap::raise_l_cornerlip) < 0);
    CHECK(fap::value(sets.emotions[6], fap::Fap::raise_l_m_eyebrow) > 0);
  }
}
