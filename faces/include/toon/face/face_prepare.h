// Making a head that was not built for toonface (a scan: one skin, lips fused, no lids) speak:
// the lip line cut along the mouth's feature points, a mouth cavity, lids over the eye openings.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "toon/base/result.h"
#include "toon/face/face.h"
#include "toon/face/rig.h"

namespace toon::face {

// The edges of the propagated skin and mouth objects that join the upper lip to the lower one
// across the mouth line between the lip corners (8.3, 8.4): where there are any, opening the
// mouth stretches skin across it instead of parting the lips.
size_t fusedLipEdges(const Face& face, const Rig& rig);

struct PrepareOptions {
  bool cut_lips = true;    // cut the lip line where the lips are fused
  bool add_cavity = true;  // add a mouth cavity where there is none
  bool add_lids = true;    // add eyelids where there are none
  bool add_teeth = false;  // add upper and lower teeth where there are none (needs 9.8–9.11)
};

struct PrepareReport {
  size_t cut_edges = 0;            // lip-joining edges cut
  size_t cut_vertices = 0;         // vertices added along the cut (two per cut edge)
  bool added_cavity = false;       // a mouth.cavity object was added
  int added_lids = 0;              // lid objects added (0, 2 or 4)
  bool added_teeth = false;        // teeth.upper and teeth.lower were added
  std::vector<std::string> notes;  // one line per change, for the CLI
};

// A new face that can open its mouth and blink: (1) every fused lip edge cut, each crossing point
// made twice, the upper copy bound to the upper lip and the lower to the lower (the copies a
// thousandth of ES0 apart), so the lips part along the mouth line from corner to corner; (2) where
// there is no mouth cavity, a closed inward-facing ellipsoid behind the lips, 1.3 MW0 wide, dark
// red; (3) where there are no lids, upper and lower lids for each eye: lunes on the sphere through
// the pupil and the eye's corners (3.7/3.11, 3.8/3.12), their margins great circles through the
// pupil's lid points (3.1–3.4) as docs/faces.md asks of lids, in the skin's colour. Fails where
// the face has no rig (missing feature points), saying what to add. (4) With add_teeth, where
// the face has none and has the teeth points 9.8–9.11, a curved row of upper and of lower teeth
// behind the lips between those heights, 0.75 × MW0 wide.
base::Result<Face> preparedFace(const Face& face, const PrepareOptions& options,
                                PrepareReport* report = nullptr);

// The sphere a face's eye turns about and its lids lie on where it has no eyeball object: through
// the pupil (3.5 or 3.6) and, where the face has them, its corners; else one of the iris diameter
// behind the pupil. Side 0 left, 1 right. The rig's and the lids' one definition.
void eyeSphereWithoutEyeball(const Face& face, const fap::FapUnits& units, int side,
                             glm::vec3& centre, float& radius);

}  // namespace toon::face
