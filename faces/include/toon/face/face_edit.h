// Making a new face by moving feature points (Tinky §4), through the same triangles as the FAPs.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "toon/base/result.h"
#include "toon/face/face.h"

namespace toon::face {

struct PointMove {
  fap::FeaturePointId point;
  glm::vec3 offset{0.0f};  // metres, face space
  friend bool operator==(const PointMove&, const PointMove&) = default;
};

// A new face whose feature points are moved by the offsets and whose meshes follow: propagated
// objects through their feature-point triangles, eyeballs and lids with their pupil (3.5, 3.6),
// teeth with their points (9.8–9.11), the tongue with its own. Fails where the face has no rig,
// and for an offset that is not finite or longer than the face's bounding-box diagonal.
base::Result<Face> editedFace(const Face& face, std::span<const PointMove> moves);

}  // namespace toon::face
