// What `toonface face check` reports: objects, feature points, FAPU, bound vertices, problems.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "toon/face/face.h"
#include "toon/face/rig.h"

namespace toon::face {

struct ObjectReport {
  std::string name;
  ObjectKind kind = ObjectKind::extra;
  ObjectMotion motion = ObjectMotion::fixed;
  size_t vertices = 0;
  size_t triangles = 0;
  size_t inside = 0;  // propagated: vertices inside a feature-point triangle
  size_t faded = 0;   // propagated: outside every triangle, moving with the fade rule
  size_t still = 0;   // propagated: too far from every triangle to move
};

struct FaceReport {
  std::vector<ObjectReport> objects;
  std::vector<fap::FeaturePointId> present;
  std::vector<fap::FeaturePointId> missing;  // of the 84
  std::vector<std::string> problems;         // why the face cannot be animated, and what to add
  fap::FapUnits units;                       // valid where problems is empty
  bool animatable() const { return problems.empty(); }
};

// Checks a face: which objects were recognised, which feature points are there, the FAPU, how the
// rig binds each object's vertices, and what keeps it from being animated.
FaceReport checkFace(const Face& face);

}  // namespace toon::face
