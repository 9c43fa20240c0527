// PDE template expressions: curves (each M points, open or closed) and the patch table saying which
// four curves bound which patch, in order (docs/pde.md holds the format and the layout).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "toon/base/result.h"
#include "toon/fap/feature_point.h"

namespace toon::expr {

struct Curve {
  int id = 0;
  bool closed = false;  // a loop (periodic); open curves are reflected to make them periodic
  std::string name;
  std::vector<glm::dvec3> points;  // M samples, metres; sample j means the same place on every
                                   // curve of a patch
  friend bool operator==(const Curve&, const Curve&) = default;
};

struct Patch {
  std::string name;
  std::string region;         // forehead, brows, nose, mouth_top, mouth_bottom, chin, eye_l, …
  double a = 0.5;             // the PDE's smoothing parameter
  int rows = 4;               // u samples between two neighbouring curves
  std::array<int, 4> curves;  // curve ids, in u order
  friend bool operator==(const Patch&, const Patch&) = default;
};

// A feature point of the template: sample `sample` of curve `curve`.
struct Landmark {
  fap::FeaturePointId point;
  int curve = 0;
  int sample = 0;
  friend bool operator==(const Landmark&, const Landmark&) = default;
};

struct CurveSet {
  std::string expression;  // "neutral", "A", "joy", …
  int samples = 0;         // M, points per curve
  std::vector<Curve> curves;
  std::vector<Patch> patches;
  std::vector<Landmark> landmarks;  // where the template's feature points lie, for alignment
  friend bool operator==(const CurveSet&, const CurveSet&) = default;
  // The curve with this id, or nullptr.
  const Curve* curve(int id) const;
};

// Parses .curves text; errors name file:line:column and what was expected.
base::Result<CurveSet> parseCurveSet(std::string_view text, std::string_view file);
base::Result<CurveSet> readCurveSet(const std::string& path);

// The text of a curve set: parseCurveSet(curveSetText(s)) gives back s — its layout (samples,
// patches with their a, landmarks) exactly, its points to 9 decimals.
std::string curveSetText(const CurveSet& set);

// Whether two sets have the same patch table and curves of the same ids, kinds and sizes (an
// expression of the same template).
bool sameLayout(const CurveSet& a, const CurveSet& b);

}  // namespace toon::expr
