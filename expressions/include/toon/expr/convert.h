// The PDE path end to end: a template folder (neutral.curves, one .curves per pose, index.txt
// naming the pose of each MPEG-4 viseme and expression) retargeted onto a face, giving per-vertex
// displacements (morph targets) and a 68-value FAP line for each viseme and expression.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "toon/expr/retarget.h"
#include "toon/fap/expression_sets.h"

namespace toon::expr {

struct ConvertedExpression {
  std::string target;  // "PP", "joy", …
  std::string pose;    // the template expression it came from: "B_M_P", "joy", …
  std::vector<glm::dvec3> displacements;  // per target point (FaceTarget order), metres
  fap::Frame line;                        // the FAP line
};

struct Conversion {
  FaceTarget target;
  std::vector<Match> matches;
  std::vector<std::string> patch_regions;        // the template's region of each patch
  std::vector<ConvertedExpression> expressions;  // index.txt's order: the 15 visemes, then the 7
  double surfaces_ms = 0;  // reading the templates and solving the poses' surfaces
  double retarget_ms = 0;  // the neutral's surface, alignment, matching, displacements, FAP lines
  fap::ExpressionSets sets() const;  // the FAP lines as viseme and emotion sets
};

// Reads the templates in `folder` and retargets them onto the face.
fap::Result<Conversion> convertTemplates(const std::string& folder, const face::Face& face,
                                         const face::Rig& rig, const RetargetOptions& options = {});

}  // namespace toon::expr
