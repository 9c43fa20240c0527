// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/face_check.h"

#include <algorithm>

namespace toon::face {

FaceReport checkFace(const Face& face) {
  FaceReport r;
  for (int i = 0; i < fap::kFeaturePointCount; ++i) {
    const fap::FeaturePointId id = fap::featurePointAt(i);
    (face.points.present[static_cast<size_t>(i)] ? r.present : r.missing).push_back(id);
  }
  bool has_skin = false;
  for (const Object& o : face.objects)
    has_skin = has_skin || o.kind == ObjectKind::skin;
  if (!has_skin) r.problems.push_back("no skin: name the head's mesh node 'skin' (or 'head')");
  fap::Result<Rig> rig = buildRig(face);
  if (!rig) r.problems.push_back(rig.error().message);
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
