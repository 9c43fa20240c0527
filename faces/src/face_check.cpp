// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/face_check.h"

#include <algorithm>

#include "toon/face/face_prepare.h"

namespace toon::face {
namespace {

bool hasKind(const Face& face, ObjectKind k) {
  return findObject(face, k).has_value();
}

void warnAboutObjects(const Face& face, FaceReport& r) {
  const bool lids =
      hasKind(face, ObjectKind::lid_upper_l) || hasKind(face, ObjectKind::lid_upper_r) ||
      hasKind(face, ObjectKind::lid_lower_l) || hasKind(face, ObjectKind::lid_lower_r);
  if (!lids) {
    r.warnings.push_back(
        "no eyelids (lid.upper.L, lid.lower.L, ...): cannot blink; the lid FAPs 19-22 change "
        "nothing (blinks, winks, the lids of every emotion); 'face prepare' adds lids");
  }
  if (r.fused_lip_edges > 0) {
    r.warnings.push_back(
        "lips fused: " + std::to_string(r.fused_lip_edges) +
        " edges join the upper lip to the lower across the mouth line between 8.3 and 8.4: "
        "cannot open the mouth; open_jaw and the lip FAPs stretch the skin into a flap instead "
        "of parting the lips (every open viseme: aa, E, oh ...); 'face prepare' cuts the lip "
        "line");
  }
  if (!hasKind(face, ObjectKind::mouth_cavity)) {
    r.warnings.push_back(
        "no mouth cavity (mouth.cavity): an open mouth shows the back of the lips and whatever "
        "lies behind them instead of a dark inside; 'face prepare' adds one");
  }
  if (!hasKind(face, ObjectKind::eyeball_l) || !hasKind(face, ObjectKind::eyeball_r)) {
    r.warnings.push_back(
        "no eyeballs (eye.L, eye.R): no gaze; the eyeball FAPs 23-28 and the pupils' 29-30 "
        "change nothing");
  }
  if (!hasKind(face, ObjectKind::teeth_upper) || !hasKind(face, ObjectKind::teeth_lower)) {
    r.warnings.push_back(
        "no teeth (teeth.upper, teeth.lower): an open mouth shows no teeth; the lower teeth "
        "points 9.9 and 9.11 move nothing");
  }
  if (!hasKind(face, ObjectKind::tongue)) {
    r.warnings.push_back(
        "no tongue: the tongue FAPs 43-47 change nothing (the tongue of th, DD, nn and "
        "l-like visemes does not show)");
  }
}

}  // namespace

std::string requiredRole(fap::FeaturePointId id) {
  struct Named {
    fap::FeaturePointId id;
    const char* role;
  };
  static constexpr Named kFapu[] = {{{3, 1}, "FAPU IRISD0 (upper lid, with 3.3)"},
                                    {{3, 3}, "FAPU IRISD0 (lower lid, with 3.1)"},
                                    {{3, 5}, "FAPU ES0 and ENS0 (left pupil)"},
                                    {{3, 6}, "FAPU ES0 and ENS0 (right pupil)"},
                                    {{9, 15}, "FAPU ENS0 and MNS0 (nose bottom)"},
                                    {{2, 2}, "FAPU MNS0 (upper lip middle)"},
                                    {{8, 3}, "FAPU MW0 (left lip corner)"},
                                    {{8, 4}, "FAPU MW0 (right lip corner)"},
                                    {{7, 1}, "head pivot (FAPs 48-50 turn the head about it)"}};
  for (const Named& n : kFapu) {
    if (n.id == id) return n.role;
  }
  const std::vector<fap::FeaturePointId> req = requiredPoints();
  if (std::find(req.begin(), req.end(), id) != req.end()) {
    return "corner of the feature-point triangles that move the skin";
  }
  return "";
}

FaceReport checkFace(const Face& face) {
  FaceReport r;
  std::vector<std::string> required_missing;
  for (int i = 0; i < fap::kFeaturePointCount; ++i) {
    const fap::FeaturePointId id = fap::featurePointAt(i);
    if (face.points.present[static_cast<size_t>(i)]) {
      r.present.push_back(id);
      continue;
    }
    r.missing.push_back(id);
    const std::string role = requiredRole(id);
    r.missing_points.push_back({id, !role.empty(), role});
    if (!role.empty()) required_missing.push_back(fap::featurePointName(id));
  }
  bool has_skin = false;
  for (const Object& o : face.objects)
    has_skin = has_skin || o.kind == ObjectKind::skin;
  if (!has_skin) r.problems.push_back("no skin: name the head's mesh node 'skin' (or 'head')");
  base::Result<Rig> rig = base::Error{};
  if (!required_missing.empty()) {
    std::string list;
    for (const std::string& n : required_missing)
      list += (list.empty() ? "" : " ") + n;
    r.problems.push_back(std::to_string(required_missing.size()) +
                         " required feature points missing: " + list +
                         ": add an empty node named fp.G.I for each, under the object it "
                         "belongs to (docs/faces.md lists what each is for)");
  } else {
    rig = buildRig(face);
    if (!rig) r.problems.push_back(rig.error().message);
  }
  if (rig) r.fused_lip_edges = fusedLipEdges(face, rig.value());
  if (r.problems.empty()) warnAboutObjects(face, r);
  for (size_t i = 0; i < face.objects.size(); ++i) {
    const Object& o = face.objects[i];
    ObjectReport orep{
        o.name, o.kind, ObjectMotion::fixed, o.positions.size(), o.indices.size() / 3, 0, 0, 0};
    if (rig) {
      const ObjectRig& b = rig.value().objects[i];
      orep.motion = b.motion;
      if (b.motion == ObjectMotion::propagated) {
        for (const Run& run : b.runs) {
          for (uint32_t v = run.first; v < run.first + run.count; ++v) {
            if (run.point[0] == kNoPoint) {
              ++orep.still;
            } else if (b.outside[v]) {
              ++orep.faded;
            } else {
              ++orep.inside;
            }
          }
        }
      }
    }
    r.objects.push_back(orep);
  }
  if (rig) r.units = rig.value().units;
  return r;
}

}  // namespace toon::face
