// The PDE path end to end: a template folder (neutral.curves, one .curves per pose, index.txt
// naming the pose of each MPEG-4 viseme and expression) retargeted onto a face, giving per-vertex
// displacements (morph targets) and a 68-value FAP line for each viseme and expression.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "toon/expr/retarget.h"
#include "toon/face/deform.h"
#include "toon/face/face.h"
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

// How closely an expression's FAP line, played through the rig's feature-point triangles,
// reproduces its retargeted shape over the mouth region (vertices matched with weight ≥ 0.5 inside
// the lips' patches): mean and largest distance in MW0, over `vertices` vertices.
struct MouthFit {
  double mean = 0, max = 0;
  size_t vertices = 0;
};
MouthFit mouthFit(const face::Rig& rig, const Conversion& c, const ConvertedExpression& e);

// What writeConversion wrote: the worst mean and max mouth-region error over the expressions.
struct ConversionSummary {
  size_t visemes = 0, emotions = 0;
  double worst_mean = 0, worst_max = 0;
};

// Writes a conversion into `folder` (made if missing), atomically: visemes.expr and emotions.expr
// (one 68-value FAP line per viseme and expression) and index.txt (each target's pose and its
// mouthFit, headed by the template folder's and the face file's names).
base::Result<ConversionSummary> writeConversion(const std::string& folder, const Conversion& c,
                                                const face::Rig& rig,
                                                const std::string& templates_name,
                                                const std::string& face_name);

// The face with the retargeted shapes as morph targets, one per viseme (the avatar tools' names,
// viseme_sil … viseme_U, with the MPEG-4 names beside them) and per expression: the skin, lips,
// nose and brows as the PDE surfaces move them; the lids, the lower teeth and the tongue as the
// rig moves them for the expression's FAP line (the lids turn, teeth and tongue ride the jaw),
// and the hair with the skin nearest to it (so a raised forehead does not pass through it).
face::Face faceWithMorphTargets(const face::Face& face, const face::Rig& rig, const Conversion& c);

// The pose of an expression's retargeted shape itself (rest + displacements, normals to match),
// to draw beside the pose its FAP line gives.
face::Pose retargetedPose(const face::Rig& rig, const Conversion& c, const ConvertedExpression& e);

// Reads the templates in `folder` and retargets them onto the face.
base::Result<Conversion> convertTemplates(const std::string& folder, const face::Face& face,
                                          const face::Rig& rig,
                                          const RetargetOptions& options = {});

}  // namespace toon::expr
