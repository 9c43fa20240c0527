// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/face_edit.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "toon/face/deform.h"
#include "toon/face/rig.h"

namespace toon::face {

namespace {

// The diagonal of the box around every vertex of the face, in metres.
float faceSize(const Face& face) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const Object& o : face.objects) {
    for (const glm::vec3& p : o.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  return hi.x >= lo.x ? glm::length(hi - lo) : 0.0f;
}

}  // namespace

base::Result<Face> editedFace(const Face& face, std::span<const PointMove> moves) {
  // A point moved further than the whole face is a typo or an attack, not an edit.
  const float size = faceSize(face);
  for (const PointMove& m : moves) {
    const std::string name = "fp." + fap::featurePointName(m.point);
    if (!std::isfinite(m.offset.x) || !std::isfinite(m.offset.y) || !std::isfinite(m.offset.z))
      return base::plainError("the move of " + name + " is not finite");
    if (glm::length(m.offset) > size) {
      return base::plainError("the move of " + name + " (" + std::to_string(glm::length(m.offset)) +
                              " m) is longer than the face is wide (" + std::to_string(size) +
                              " m)");
    }
  }
  base::Result<Rig> built = buildRig(face);
  if (!built) return built.error();
  const Rig& rig = built.value();
  std::array<glm::vec3, kRigPointCount> d{};
  for (const PointMove& m : moves)
    d[rigPointIndex(m.point)] += m.offset;
  for (fap::FeaturePointId id : kGlabellaCorners)
    d[rigPointIndex(kGlabella)] += d[rigPointIndex(id)] / 4.0f;

  Face out = face;
  auto average = [&](std::initializer_list<fap::FeaturePointId> ids) {
    glm::vec3 s(0);
    for (auto id : ids)
      s += d[rigPointIndex(id)];
    return s / static_cast<float>(ids.size());
  };
  for (size_t oi = 0; oi < rig.objects.size(); ++oi) {
    const ObjectRig& o = rig.objects[oi];
    Object& obj = out.objects[oi];
    glm::vec3 rigid(0);
    switch (o.motion) {
      case ObjectMotion::eyeball:
      case ObjectMotion::eyelid:
        rigid = o.side == 0 ? d[rigPointIndex({3, 5})] : d[rigPointIndex({3, 6})];
        break;
      case ObjectMotion::jaw:
        rigid = average({{9, 9}, {9, 11}});
        break;
      case ObjectMotion::fixed:
        if (obj.kind == ObjectKind::teeth_upper) rigid = average({{9, 8}, {9, 10}});
        break;
      default:
        break;
    }
    for (const Run& run : o.runs) {
      if (run.point[0] == kNoPoint) continue;
      for (uint32_t i = run.first; i < run.first + run.count; ++i) {
        obj.positions[o.source[i]] +=
            o.w0[i] * d[run.point[0]] + o.w1[i] * d[run.point[1]] + o.w2[i] * d[run.point[2]];
      }
    }
    if (rigid != glm::vec3(0)) {
      for (glm::vec3& p : obj.positions)
        p += rigid;
    }
    // Normals from the new shape, as deform() turns them.
    std::vector<glm::vec3> pos(o.source.size()), normals(o.source.size());
    for (size_t i = 0; i < o.source.size(); ++i)
      pos[i] = obj.positions[o.source[i]];
    deformedNormals(o, pos, glm::mat3(1.0f), normals);
    for (size_t i = 0; i < o.source.size(); ++i)
      obj.normals[o.source[i]] = normals[i];
  }
  for (const PointMove& m : moves) {
    auto& p = out.points.position[rigPointIndex(m.point)];
    if (!out.points.present[rigPointIndex(m.point)]) continue;
    p[0] += m.offset.x;
    p[1] += m.offset.y;
    p[2] += m.offset.z;
  }
  return out;
}

}  // namespace toon::face
