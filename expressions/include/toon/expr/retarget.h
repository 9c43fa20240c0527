// Motion retargeting (the PDE talking head's step 3): the neutral template surface is aligned to a
// face (a similarity from corresponding feature points, then a radial-basis pre-warp that lands
// them exactly), every movable face vertex finds its nearest template point within its region map
// (kd-trees per region, refined on the analytic surface), and an expression's motion there —
// expression surface point minus neutral surface point, rotated and scaled back into the face's
// frame, feathered at region borders — becomes the vertex's displacement. Measured at the
// feature points and divided by FAPU, it becomes a 68-value FAP line.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "toon/base/result.h"
#include "toon/expr/curve_set.h"
#include "toon/expr/pde_surface.h"
#include "toon/face/rig.h"
#include "toon/fap/frame.h"

namespace toon::expr {

// Which template regions a target point may match: the mouth splits the face in two.
enum class RegionGroup : uint8_t {
  none,    // not retargeted (eyeballs, lids, teeth, tongue, hair, ears: moved by the rig)
  top,     // forehead, brows, eyes, nose and cheeks, upper lip
  bottom,  // lower lip, chin
};

struct RetargetTarget {
  std::vector<glm::dvec3> points;                                     // face space, metres
  std::vector<RegionGroup> groups;                                    // one per point
  std::vector<std::pair<fap::FeaturePointId, glm::dvec3>> landmarks;  // the face's feature points
};

struct RetargetOptions {
  bool prewarp = true;  // the radial-basis warp after the similarity
  int v_split = 3;      // grid resolution over v (per curve interval)
  double reach = 0.25;  // × template eye separation: farther points fade to no motion
};

struct Match {
  int patch = -1;  // -1: no match (the point does not move)
  double u = 0, v = 0;
  double weight = 0;  // feathering: 1 inside a region, falling to 0 at its border and beyond reach
  int blend_patch = -1;  // eye regions blend toward the surrounding patch near their border
  double blend_u = 0, blend_v = 0, blend = 0;
};

class Retargeter {
 public:
  // Aligns the neutral template to the target and finds every point's match.
  static base::Result<Retargeter> create(const CurveSet& neutral, const RetargetTarget& target,
                                         const RetargetOptions& options = {});

  // Per target point, the displacement that expression's motion gives it (face space, metres).
  // The expression must have the neutral's layout.
  base::Result<std::vector<glm::dvec3>> displacements(const CurveSet& expression);
  // The same from the expression's surface, already solved (its set must have the neutral's
  // layout).
  std::vector<glm::dvec3> displacements(const Surface& expression) const;

  const std::vector<Match>& matches() const { return matches_; }
  double scale() const { return scale_; }  // template units per face unit

 private:
  CurveSet neutral_;
  Surface neutral_surface_;
  PdeSolver solver_;
  std::vector<Match> matches_;
  glm::dmat3 rotation_{1.0};
  double scale_ = 1.0;
};

// A face as a retargeting target: every rig object's vertices in rig order (object after object;
// only the propagated skin, lips, nose and brows get a region group), then the rig's points (the
// 84 feature points and the glabella), then a second copy of the mouth corners matched to the
// lower lip (a corner belongs to both lips).
struct FaceTarget {
  RetargetTarget target;
  std::vector<size_t> object_offset;  // where each rig object's vertices start in target.points
  size_t point_offset = 0;            // where the rig points start
  std::vector<std::pair<size_t, size_t>> corner_twins;  // (rig point, index of its lower twin)
};

FaceTarget faceTarget(const face::Face& face, const face::Rig& rig);

// The rig points' displacements from a target's displacements (corners: the mean of the upper
// and lower lip's), with which of them are known (in a region).
std::vector<glm::dvec3> pointDisplacements(const FaceTarget& target,
                                           const std::vector<glm::dvec3>& displacements,
                                           const std::vector<Match>& matches,
                                           std::vector<bool>& known);

// The FAP line that, played through the rig's feature-point triangles, comes closest (least
// squares) to displacing the feature points by `fp_displacements` (rig point order; NaN where
// unknown): the lip, jaw, cheek, nose and brow FAPs; the eyelids from the lid displacement.
fap::Frame fapLine(const face::Rig& rig, const std::vector<glm::dvec3>& fp_displacements,
                   const std::vector<bool>& known);

// Sets the eyelid FAPs (19-22) of `line` from the template itself, in FAPU: the vertical motion
// of the top and bottom of each eye region's lid opening (its patch's first loop) in the
// expression, over the opening's neutral height — MPEG-4's IRISD0, the lids being tangent to the
// iris in the neutral face. A face's lids are rigid caps on eyeballs that stand off the
// template's surface, where retargeting by nearest point fades their motion away; FAPU carry it
// to any face, as MPEG-4 means them to. Leaves the lids as they are where the template has no
// eye regions.
void setLidFaps(const CurveSet& neutral, const CurveSet& expression, fap::Frame& line);

}  // namespace toon::expr
