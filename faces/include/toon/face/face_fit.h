// Proposing the 84 feature points on a head mesh from none or a few hints (the PDE paper's future
// work, "automating the facial map extraction").
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "toon/base/result.h"
#include "toon/face/face.h"

namespace toon::face {

// A point layout learnt from faces whose points are known: each point in a frame set by the five
// anchors (the pupils 3.5 and 3.6, the nose tip 9.3 and the lip corners 8.3 and 8.4): x in eye
// separations from the pupils' middle, y in eye-to-mouth heights, z in eye-to-nose-tip depths.
struct PointTemplate {
  std::array<glm::vec3, fap::kFeaturePointCount> position{};  // anchor frame
  std::array<ObjectKind, fap::kFeaturePointCount> kind{};     // the object it lies on
  std::array<bool, fap::kFeaturePointCount> on_surface{};     // on its object's surface
  std::array<int, fap::kFeaturePointCount> mirror{};          // its mirror image (itself: midline)
  glm::vec3 skin_lo{0.0f}, skin_hi{0.0f};                     // the skin's bounds, anchor frame
  // Each point within the bounds of its object (0..1 per axis; the skin's for skin points) and
  // within the skin's bounds.
  std::array<glm::vec3, fap::kFeaturePointCount> in_object{};
  std::array<glm::vec3, fap::kFeaturePointCount> in_skin{};
};

// The layout of the given faces (each needs the five anchors and every point), their mean after
// mapping each into the anchor frame; fails where a face lacks a point.
base::Result<PointTemplate> pointTemplate(std::span<const Face* const> faces);

struct PointHint {
  fap::FeaturePointId id;
  glm::vec3 position{0.0f};  // face space, metres
};

struct FitReport {
  int hints = 0;                     // hints used
  std::vector<std::string> anchors;  // how each anchor was found: "hint", "eyeball", "nose tip"…
};

// The 84 feature points proposed for a face: each point of an object the face has (eyes, lids,
// brows, nose, lips, ears, teeth, tongue, hair) placed at its template place within the object's
// bounds (region matching); the skin's points mapped by a per-axis scale and offset fitted to the
// hints (with none, to the skin's bounds, then to the pupils found on the eyeballs and the nose
// tip found as the skin's foremost point near the midline), those far from the anchors (head
// pivot, ears, hairline and the back of the head) within the skin's bounds; each point put on its
// object's surface (ear points on the skin beside the ear; on the front, the foremost point
// straight ahead along -Z, else the closest point), the nose tip snapped to the foremost point near
// it, and mirror pairs made symmetric about the midline; hints are kept as given. Fails where the
// face has no skin or a hint is not finite.
base::Result<Face> fittedFace(const Face& face, const PointTemplate& tmpl,
                              std::span<const PointHint> hints, FitReport* report = nullptr);

// The anchors a user clicks: the pupils, the nose tip and the lip corners.
inline constexpr std::array<fap::FeaturePointId, 5> kFitAnchors = {
    {{3, 5}, {3, 6}, {9, 3}, {8, 3}, {8, 4}}};

}  // namespace toon::face
