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

// A feature point the face lacks: required ones keep it from being animated.
struct MissingPoint {
  fap::FeaturePointId id;
  bool required = false;  // a FAPU point, the head pivot or a feature-point triangle's corner
  std::string role;       // what the point is for ("FAPU ES0", "head pivot", "triangle corner")
};

struct FaceReport {
  std::vector<ObjectReport> objects;
  std::vector<fap::FeaturePointId> present;
  std::vector<fap::FeaturePointId> missing;  // of the 84
  std::vector<MissingPoint> missing_points;  // the same, each marked required or optional
  std::vector<std::string> problems;         // why the face cannot be animated, and what to add
  std::vector<std::string> warnings;         // what an animatable face cannot do, and the cost
  size_t fused_lip_edges = 0;                // edges joining the lips (fusedLipEdges)
  fap::FapUnits units;                       // valid where problems is empty
  bool animatable() const { return problems.empty(); }
};

// Checks a face, reporting everything in one go: which objects were recognised, every feature
// point present and missing (required or optional), the FAPU, how the rig binds each object's
// vertices, what keeps it from being animated (problems) and what it cannot do although it
// animates (warnings: no lids, fused lips, no mouth cavity, no eyeballs, no teeth or tongue).
FaceReport checkFace(const Face& face);

// What a feature point is for, where the rig needs it ("FAPU ES0 (eye separation)", "head
// pivot", "triangle corner"), or "" for an optional point.
std::string requiredRole(fap::FeaturePointId id);

}  // namespace toon::face
