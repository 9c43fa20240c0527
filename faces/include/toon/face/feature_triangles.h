// The predefined triangulation of feature points (Tinky §4.2, after Kurihara and Arai), written
// once in feature-point ids so that it serves every face.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <span>

#include "toon/fap/feature_point.h"

namespace toon::face {

using FeatureTriangle = std::array<fap::FeaturePointId, 3>;

// A point the table adds to the standard's 84: the glabella, between the brows, at the mean of
// 4.1, 4.2, 9.6 and 9.7 and moving with their mean. Its id uses group 0, which no standard point
// has.
inline constexpr fap::FeaturePointId kGlabella{0, 1};
inline constexpr std::array<fap::FeaturePointId, 4> kGlabellaCorners = {
    {{4, 1}, {4, 2}, {9, 6}, {9, 7}}};

// Points a rig tracks: the 84 and the glabella, which takes index 84.
inline constexpr int kRigPointCount = fap::kFeaturePointCount + 1;

// The rig's index of a point: the dense index for the 84, 84 for the glabella.
size_t rigPointIndex(fap::FeaturePointId id);

// Triangles of the face above the mouth line: forehead, brows, eyes' surroundings, nose, cheeks,
// upper lip and ears. Counter-clockwise in the cylindrical (u, v) projection (u toward the face's
// left, v up).
std::span<const FeatureTriangle> upperFaceTriangles();

// Triangles below the mouth line: lower lip, chin and jaw. The two sets share the edges of the
// mouth corners and the jaw line (8.4–2.14, 8.3–2.13, …) and nothing else, so the lips part while
// the skin stays whole.
std::span<const FeatureTriangle> lowerFaceTriangles();

}  // namespace toon::face
