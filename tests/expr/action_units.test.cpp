// The FACS action units of the PDE template (tools/templategen.py writes AU<n>.curves), retargeted
// onto each bundled face: each moves its feature points the way FACS says, and the six emotions
// built from them reach the MPEG-4 archetypal profiles' amplitudes (docs/expressions.md).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "../bundled_faces.h"
#include "toon/expr/convert.h"
#include "toon/face/deform.h"
#include "toon/face/gltf_io.h"

using namespace toon;

namespace {

const std::string kTemplates = std::string(TOON_SOURCE_DIR) + "/expressions/templates/generic";

expr::CurveSet read(const std::string& name) {
  auto s = expr::readCurveSet(kTemplates + "/" + name + ".curves");
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().text()));
  return s.value();
}

// One bundled face with its retargeter, and what a template pose does to its feature points.
struct Target {
  face::Face face;
  face::Rig rig;
  expr::FaceTarget target;
  std::optional<expr::Retargeter> retargeter;

  explicit Target(const char* name) {
    auto f = face::loadFace(std::string(TOON_SOURCE_DIR) + "/faces/models/" + name + ".glb");
    REQUIRE(f.ok());
    face = std::move(f.value());
    auto r = face::buildRig(face);
    REQUIRE(r.ok());
    rig = std::move(r.value());
    target = expr::faceTarget(face, rig);
    auto rt = expr::Retargeter::create(read("neutral"), target.target);
    REQUIRE(rt.ok());
    retargeter.emplace(std::move(rt.value()));
  }

  // The pose's FAP line, as visemes convert makes it.
  fap::Frame line(const std::string& pose) {
    auto d = retargeter->displacements(read(pose));
    REQUIRE(d.ok());
    std::vector<bool> known;
    const auto points = expr::pointDisplacements(target, d.value(), retargeter->matches(), known);
    fap::Frame f = expr::fapLine(rig, points, known);
    expr::setLidFaps(read("neutral"), read(pose), f);
    return f;
  }

  // Feature-point motion of a FAP line played through the rig, in units of the face's ENS0
  // (the eye–nose distance), so that the two faces' sizes compare.
  std::array<glm::vec3, face::kRigPointCount> motion(const fap::Frame& f) const {
    auto d = face::featureDisplacements(rig, f);
    for (glm::vec3& v : d)
      v /= static_cast<float>(rig.units.ens0);
    return d;
  }
};

glm::vec3 at(const std::array<glm::vec3, face::kRigPointCount>& d, int group, int index) {
  return d[face::rigPointIndex({static_cast<uint8_t>(group), static_cast<uint8_t>(index)})];
}

int32_t fapOf(const fap::Frame& f, fap::Fap fap) {
  return fap::value(f, fap);
}

}  // namespace

TEST_CASE("action units: each moves its feature points the way FACS says, on both faces") {
  using fap::Fap;
  constexpr float kSmall = 0.04f;  // of ENS0: a motion a person sees on a 640x480 face
  for (const char* name : test::kBundledFaces) {
    Target t(name);
    const auto au = [&](int n) {
      INFO(std::string(name) << " AU" << n);
      return t.motion(t.line("AU" + std::to_string(n)));
    };
    {
      INFO(std::string(name) << ": AU1 raises the inner brows (4.1, 4.2) more than the outer ones");
      const auto d = au(1);
      CHECK(at(d, 4, 1).y > kSmall);
      CHECK(at(d, 4, 2).y > kSmall);
      CHECK(at(d, 4, 1).y > at(d, 4, 5).y);
    }
    {
      INFO(std::string(name) << ": AU2 raises the outer brows (4.5, 4.6) more than the inner ones");
      const auto d = au(2);
      CHECK(at(d, 4, 5).y > kSmall);
      CHECK(at(d, 4, 6).y > kSmall);
      CHECK(at(d, 4, 5).y > at(d, 4, 1).y);
    }
    {
      INFO(std::string(name) << ": AU4 lowers the brows and draws the inner ends together");
      const auto d = au(4);
      CHECK(at(d, 4, 1).y < -kSmall);
      CHECK(at(d, 4, 2).y < -kSmall);
      CHECK(at(d, 4, 3).y < 0);
      CHECK(at(d, 4, 1).x < -kSmall / 2);  // 4.1 is on the face's left (+x): toward the middle
      CHECK(at(d, 4, 2).x > kSmall / 2);
    }
    {
      INFO(std::string(name) << ": AU5 raises the upper lids (3.1, 3.2)");
      const fap::Frame f = t.line("AU5");
      CHECK(fapOf(f, Fap::close_t_l_eyelid) < -100);
      CHECK(fapOf(f, Fap::close_t_r_eyelid) < -100);
    }
    {
      INFO(std::string(name) << ": AU6 lifts the cheeks and pushes the lower lids (3.3, 3.4) up");
      const fap::Frame f = t.line("AU6");
      CHECK(fapOf(f, Fap::close_b_l_eyelid) > 100);
      CHECK(fapOf(f, Fap::close_b_r_eyelid) > 100);
      CHECK(fapOf(f, Fap::lift_l_cheek) > 0);
    }
    {
      INFO(std::string(name) << ": AU7 raises the lower lids");
      const fap::Frame f = t.line("AU7");
      CHECK(fapOf(f, Fap::close_b_l_eyelid) > 100);
      CHECK(fapOf(f, Fap::close_b_r_eyelid) > 100);
    }
    {
      INFO(std::string(name) << ": AU9 wrinkles the nose up and lowers the inner brows");
      const fap::Frame f = t.line("AU9");
      CHECK(fapOf(f, Fap::raise_nose) > 0);
      const auto d = t.motion(f);
      CHECK(at(d, 4, 1).y < 0);
    }
    {
      INFO(std::string(name) << ": AU10 raises the upper lip (8.1, 2.2)");
      const auto d = au(10);
      CHECK(at(d, 8, 1).y > kSmall);
      CHECK(at(d, 2, 2).y > kSmall);
    }
    {
      INFO(std::string(name) << ": AU12 raises and widens the lip corners (8.3, 8.4)");
      const auto d = au(12);
      CHECK(at(d, 8, 3).y > kSmall);
      CHECK(at(d, 8, 4).y > kSmall);
      CHECK(at(d, 8, 3).x > kSmall);  // 8.3: the left corner, +x
      CHECK(at(d, 8, 4).x < -kSmall);
    }
    {
      INFO(std::string(name) << ": AU15 pulls the lip corners down");
      const auto d = au(15);
      CHECK(at(d, 8, 3).y < -kSmall);
      CHECK(at(d, 8, 4).y < -kSmall);
    }
    {
      INFO(std::string(name) << ": AU17 pushes the lower lip (8.2) up and the corners down");
      const auto d = au(17);
      CHECK(at(d, 8, 2).y > kSmall);
      CHECK(at(d, 8, 3).y < -kSmall);
      CHECK(at(d, 8, 4).y < -kSmall);
    }
    {
      INFO(std::string(name) << ": AU20 stretches the lip corners sideways");
      const auto d = au(20);
      CHECK(at(d, 8, 3).x > kSmall);
      CHECK(at(d, 8, 4).x < -kSmall);
    }
    {
      INFO(std::string(name) << ": AU23 tightens the lips: the mouth narrows");
      const auto d = au(23);
      CHECK(at(d, 8, 3).x < 0);
      CHECK(at(d, 8, 4).x > 0);
      CHECK(at(d, 2, 2).y <= 0);  // the upper lip does not lift off
    }
    {
      INFO(std::string(name) << ": AU26 drops the jaw (2.1)");
      const fap::Frame f = t.line("AU26");
      CHECK(fapOf(f, Fap::open_jaw) > 200);
      CHECK(at(t.motion(f), 2, 1).y < -kSmall);
    }
  }
}

TEST_CASE("emotions: the committed sets reach the MPEG-4 archetypal profiles' amplitudes") {
  using fap::Fap;
  // The lower ends of the ranges Raouzaiou et al. (2002) give for the six archetypal expressions,
  // FAP by FAP (FAPU), for the FAPs a reader of the face looks at; the sets meet them on both
  // faces (docs/expressions.md says where the numbers come from).
  struct Floor {
    fap::Expression e;
    Fap fap;
    int32_t least;  // the value must be at least this far from 0, on the same side
  };
  const Floor floors[] = {
      {fap::Expression::joy, Fap::raise_l_cornerlip, 260},
      {fap::Expression::joy, Fap::stretch_l_cornerlip, 160},
      {fap::Expression::joy, Fap::close_b_l_eyelid, 200},
      {fap::Expression::sadness, Fap::raise_l_i_eyebrow, 30},
      {fap::Expression::sadness, Fap::raise_l_cornerlip, -100},
      {fap::Expression::anger, Fap::raise_l_i_eyebrow, -131},
      {fap::Expression::anger, Fap::raise_l_m_eyebrow, -109},
      {fap::Expression::anger, Fap::squeeze_l_eyebrow, 29},
      {fap::Expression::fear, Fap::open_jaw, 102},
      {fap::Expression::fear, Fap::raise_l_i_eyebrow, 35},
      {fap::Expression::fear, Fap::raise_l_m_eyebrow, 14},
      {fap::Expression::disgust, Fap::lower_t_midlip, -100},
      {fap::Expression::surprise, Fap::open_jaw, 569},
      {fap::Expression::surprise, Fap::raise_l_i_eyebrow, 121},
      {fap::Expression::surprise, Fap::raise_l_m_eyebrow, 80},
      {fap::Expression::surprise, Fap::close_t_l_eyelid, -170},
  };
  for (const char* name : test::kBundledFaces) {
    auto sets = fap::readExpressionSets(std::string(TOON_SOURCE_DIR) + "/expressions/sets/" + name);
    REQUIRE(sets.ok());
    for (const Floor& f : floors) {
      const int32_t v = fap::value(sets.value().emotions[static_cast<size_t>(f.e)], f.fap);
      INFO(std::string(name) << " " << fap::expressionTable()[static_cast<size_t>(f.e)].name << " "
                             << fap::fapTable()[fap::fapIndex(f.fap)].name << " = " << v);
      CHECK((f.least > 0 ? v >= f.least : v <= f.least));
    }
  }
}
