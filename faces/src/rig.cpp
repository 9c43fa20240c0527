// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/rig.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "toon/face/face_prepare.h"
#include "toon/face/feature_triangles.h"

namespace toon::face {
namespace {

using fap::FeaturePointId;

struct Barycentric {
  float w[3];
  float distance;  // 0 inside, else distance from the triangle in the projection
};

// Barycentric coordinates of q in triangle abc, and where q lies outside, those of the triangle's
// closest point together with the distance to it.
Barycentric barycentric(glm::vec2 q, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  const glm::vec2 e0 = b - a, e1 = c - a, r = q - a;
  const float det = e0.x * e1.y - e0.y * e1.x;
  if (std::fabs(det) < 1e-12f) return {{1, 0, 0}, 1e30f};
  const float wb = (r.x * e1.y - r.y * e1.x) / det;
  const float wc = (e0.x * r.y - e0.y * r.x) / det;
  const float wa = 1 - wb - wc;
  constexpr float kEps = -1e-5f;
  if (wa >= kEps && wb >= kEps && wc >= kEps) return {{wa, wb, wc}, 0.0f};
  // Closest point on the three edges.
  Barycentric best{{1, 0, 0}, 1e30f};
  const glm::vec2 v[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const glm::vec2 p0 = v[i], p1 = v[(i + 1) % 3];
    const glm::vec2 d = p1 - p0;
    const float len2 = glm::dot(d, d);
    const float t = len2 > 0 ? std::clamp(glm::dot(q - p0, d) / len2, 0.0f, 1.0f) : 0.0f;
    const float dist = glm::length(q - (p0 + t * d));
    if (dist < best.distance) {
      best = {{0, 0, 0}, dist};
      best.w[i] = 1 - t;
      best.w[(i + 1) % 3] = t;
    }
  }
  return best;
}

float smoothstep01(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x * x * (3 - 2 * x);
}

bool isPropagated(ObjectKind k) {
  switch (k) {
    case ObjectKind::skin:
    case ObjectKind::brow_l:
    case ObjectKind::brow_r:
    case ObjectKind::nose:
    case ObjectKind::lip_upper:
    case ObjectKind::lip_lower:
    case ObjectKind::mouth:
    case ObjectKind::ear_l:
    case ObjectKind::ear_r:
      return true;
    default:
      return false;
  }
}

// Sorts an object's vertices by the run key and writes the runs.
void makeRuns(ObjectRig& o, const std::vector<std::array<uint8_t, 3>>& corner,
              const std::vector<std::array<float, 3>>& weight, const Object& obj) {
  const size_t n = obj.positions.size();
  o.source.resize(n);
  std::iota(o.source.begin(), o.source.end(), 0u);
  std::stable_sort(o.source.begin(), o.source.end(),
                   [&](uint32_t a, uint32_t b) { return corner[a] < corner[b]; });
  o.w0.resize(n);
  o.w1.resize(n);
  o.w2.resize(n);
  std::vector<uint8_t> outside(n);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t s = o.source[i];
    o.w0[i] = weight[s][0];
    o.w1[i] = weight[s][1];
    o.w2[i] = weight[s][2];
    if (o.runs.empty() || corner[o.source[o.runs.back().first]] != corner[s]) {
      o.runs.push_back(Run{i, 0, corner[s]});
    }
    ++o.runs.back().count;
    outside[i] = o.outside.empty() ? 0 : o.outside[s];
  }
  if (!o.outside.empty()) o.outside = std::move(outside);
}

// Fills source/rest/normals/indices in the order of `source`.
void reorder(ObjectRig& o, const Object& obj) {
  const size_t n = obj.positions.size();
  if (o.source.empty()) {
    o.source.resize(n);
    std::iota(o.source.begin(), o.source.end(), 0u);
  }
  std::vector<uint32_t> rig_of(n);
  o.rest.resize(n);
  o.rest_normals.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    rig_of[o.source[i]] = i;
    o.rest[i] = obj.positions[o.source[i]];
    o.rest_normals[i] = obj.normals[o.source[i]];
  }
  o.indices.resize(obj.indices.size());
  for (size_t k = 0; k < obj.indices.size(); ++k)
    o.indices[k] = rig_of[obj.indices[k]];
  std::vector<glm::vec3> around(n, glm::vec3(0));
  for (size_t t = 0; t + 2 < o.indices.size(); t += 3) {
    const uint32_t a = o.indices[t], b = o.indices[t + 1], c = o.indices[t + 2];
    const glm::vec3 nrm = glm::cross(o.rest[b] - o.rest[a], o.rest[c] - o.rest[a]);
    around[a] += nrm;
    around[b] += nrm;
    around[c] += nrm;
    o.rest_face_normals.push_back(nrm);
  }
  o.inv_area.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const float len = glm::length(around[i]);
    o.inv_area[i] = len > 0 ? 1.0f / len : 0.0f;
  }
}

}  // namespace

glm::vec2 CylinderProjection::operator()(const glm::vec3& p) const {
  return {scale * std::atan2(p.x - x0, p.z - z0), p.y};
}

std::vector<FeaturePointId> requiredPoints() {
  std::vector<FeaturePointId> out = {{3, 1}, {3, 3}, {3, 5}, {3, 6}, {9, 15},
                                     {2, 2}, {8, 3}, {8, 4}, {7, 1}};
  for (auto set : {upperFaceTriangles(), lowerFaceTriangles()}) {
    for (const FeatureTriangle& t : set) {
      for (FeaturePointId id : t) {
        if (id == kGlabella) continue;
        if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
      }
    }
  }
  return out;
}

namespace {

// Which lip an object's vertices belong to, for jawWeight.
LipSide lipSideOf(ObjectKind k) {
  if (k == ObjectKind::lip_lower) return LipSide::lower;
  if (k == ObjectKind::lip_upper) return LipSide::upper;
  return LipSide::none;
}

// The mouth line's height at x (two points at least), flat beyond its ends.
float mouthLineHeight(const std::vector<glm::vec2>& line, float x) {
  if (x <= line.front().x) return line.front().y;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    if (x <= line[i + 1].x) {
      const float t = line[i + 1].x > line[i].x ? (x - line[i].x) / (line[i + 1].x - line[i].x) : 0;
      return line[i].y + t * (line[i + 1].y - line[i].y);
    }
  }
  return line.back().y;
}

glm::vec3 rigPoint(const Rig& rig, FeaturePointId id) {
  return rig.points[static_cast<size_t>(rigPointIndex(id))];
}

// The rig's points (the 84 feature points and the glabella), FAPU, pivots and the FAP → point
// table; fails where a point the rig needs is missing.
base::Status bindPoints(const Face& face, Rig& rig) {
  for (FeaturePointId id : requiredPoints()) {
    if (!hasPoint(face, id)) {
      return base::Error{face.name, 0, 0,
                         "feature point " + fap::featurePointName(id) +
                             " is missing: add an empty node named fp." +
                             fap::featurePointName(id) + " under the object it belongs to"};
    }
  }
  auto units = fap::fapUnits(face.points);
  if (!units) return base::Error{face.name, 0, 0, units.error().message};
  rig.units = units.value();
  for (int i = 0; i < fap::kFeaturePointCount; ++i) {
    const auto& p = face.points.position[static_cast<size_t>(i)];
    rig.points[static_cast<size_t>(i)] = glm::vec3(p[0], p[1], p[2]);
  }
  glm::vec3 glabella(0);
  for (FeaturePointId id : kGlabellaCorners)
    glabella += rigPoint(rig, id) / 4.0f;
  rig.points[static_cast<size_t>(rigPointIndex(kGlabella))] = glabella;
  rig.head_pivot = rigPoint(rig, {7, 1});
  for (size_t i = 0; i < fap::kFapCount; ++i) {
    const FeaturePointId p = fap::fapTable()[i].point;
    rig.fap_point[i] = p.group == 0 ? 0 : static_cast<uint8_t>(rigPointIndex(p));
  }
  rig.fade_radius = static_cast<float>(0.5 * rig.units.es0);
  if (hasPoint(face, {6, 3}) && hasPoint(face, {6, 4})) {
    rig.tongue_half_width = 0.5f * glm::length(rigPoint(rig, {6, 3}) - rigPoint(rig, {6, 4}));
  }
  return base::Ok{};
}

// The projection's axis: the face's midline, behind the face by the ears' depth (or one eye
// separation behind the pupils where the face has no ears).
CylinderProjection cylinderProjection(const Face& face, const Rig& rig) {
  CylinderProjection proj;
  const glm::vec3 pupil_l = rigPoint(rig, {3, 5}), pupil_r = rigPoint(rig, {3, 6});
  proj.x0 = 0.5f * (pupil_l.x + pupil_r.x);
  proj.z0 = hasPoint(face, {10, 1}) && hasPoint(face, {10, 2})
                ? 0.5f * (rigPoint(rig, {10, 1}).z + rigPoint(rig, {10, 2}).z)
                : pupil_l.z - static_cast<float>(rig.units.es0);
  proj.scale = static_cast<float>(rig.units.es0);
  return proj;
}

// The mouth line in the projection, corner to corner along the middle of the closed lips and on
// along the jaw, sorted by x.
std::vector<glm::vec2> mouthLine(const Rig& rig) {
  std::vector<glm::vec2> line;
  for (auto [a, b] :
       std::initializer_list<std::pair<FeaturePointId, FeaturePointId>>{{{2, 13}, {2, 13}},
                                                                        {{8, 3}, {8, 3}},
                                                                        {{2, 4}, {2, 4}},
                                                                        {{2, 6}, {2, 8}},
                                                                        {{2, 2}, {2, 3}},
                                                                        {{2, 7}, {2, 9}},
                                                                        {{2, 5}, {2, 5}},
                                                                        {{8, 4}, {8, 4}},
                                                                        {{2, 14}, {2, 14}}}) {
    line.push_back(rig.projection(0.5f * (rigPoint(rig, a) + rigPoint(rig, b))));
  }
  std::sort(line.begin(), line.end(), [](glm::vec2 a, glm::vec2 b) { return a.x < b.x; });
  return line;
}

struct ProjectedTriangle {
  std::array<uint8_t, 3> point;
  glm::vec2 corner[3];
};

std::vector<ProjectedTriangle> projected(const Rig& rig, std::span<const FeatureTriangle> set) {
  std::vector<ProjectedTriangle> out;
  for (const FeatureTriangle& t : set) {
    ProjectedTriangle p;
    for (int k = 0; k < 3; ++k) {
      p.point[static_cast<size_t>(k)] =
          static_cast<uint8_t>(rigPointIndex(t[static_cast<size_t>(k)]));
      p.corner[k] = rig.projection(rig.points[p.point[static_cast<size_t>(k)]]);
    }
    out.push_back(p);
  }
  return out;
}

// Eyes: the centre and radius of each eyeball object's bounding sphere (or, where the face has no
// eyeball object, the sphere through the pupil and the eye's corners: eyeSphereWithoutEyeball).
void bindEyes(const Face& face, Rig& rig) {
  for (int side = 0; side < 2; ++side) {
    const std::optional<int> eye =
        findObject(face, side == 0 ? ObjectKind::eyeball_l : ObjectKind::eyeball_r);
    EyeRig& e = rig.eyes[static_cast<size_t>(side)];
    e.pupil_centre = rigPoint(rig, side == 0 ? FeaturePointId{3, 5} : FeaturePointId{3, 6});
    if (!eye) {
      eyeSphereWithoutEyeball(face, rig.units, side, e.centre, e.radius);
      continue;
    }
    const Object& obj = face.objects[static_cast<size_t>(*eye)];
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : obj.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    e.centre = 0.5f * (lo + hi);
    e.radius = 0.5f * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  }
}

// A propagated object: each vertex bound to the feature-point triangle it projects into (of the
// upper or lower face), or to the nearest one, faded to nothing over fade_radius.
void bindPropagated(const Rig& rig, const Object& obj, const std::vector<ProjectedTriangle>& upper,
                    const std::vector<ProjectedTriangle>& lower, ObjectRig& o) {
  const size_t n = obj.positions.size();
  const ObjectKind k = obj.kind;
  o.motion = ObjectMotion::propagated;
  std::vector<std::array<uint8_t, 3>> corner(n);
  std::vector<std::array<float, 3>> weight(n);
  std::vector<float> jaw(n);
  o.outside.assign(n, 0);
  for (size_t v = 0; v < n; ++v) {
    const glm::vec2 q = rig.projection(obj.positions[v]);
    bool lower_face = k == ObjectKind::lip_lower;
    if (k == ObjectKind::skin || k == ObjectKind::mouth) lower_face = belowMouthLine(rig, q);
    const std::vector<ProjectedTriangle>& set = lower_face ? lower : upper;
    // Inside a triangle: its barycentrics. Else the nearest triangle's closest point, faded
    // smoothly to nothing over fade_radius.
    Barycentric best{{0, 0, 0}, 1e30f};
    size_t best_t = 0;
    float best_min = -1e30f;
    for (size_t t = 0; t < set.size(); ++t) {
      const Barycentric b = barycentric(q, set[t].corner[0], set[t].corner[1], set[t].corner[2]);
      const float min_w = std::min({b.w[0], b.w[1], b.w[2]});
      if (b.distance < best.distance ||
          (b.distance == 0 && best.distance == 0 && min_w > best_min)) {
        best = b;
        best_t = t;
        best_min = min_w;
      }
    }
    float fade = 1.0f;
    if (best.distance > 0) {
      fade = 1.0f - smoothstep01(best.distance / rig.fade_radius);
      o.outside[v] = 1;
    }
    jaw[v] = jawWeight(rig, obj.positions[v], lipSideOf(k));
    if (fade <= 0.0f) {
      corner[v] = {kNoPoint, kNoPoint, kNoPoint};
      weight[v] = {0, 0, 0};
    } else {
      corner[v] = set[best_t].point;
      weight[v] = {best.w[0] * fade, best.w[1] * fade, best.w[2] * fade};
    }
  }
  makeRuns(o, corner, weight, obj);
  if (std::any_of(jaw.begin(), jaw.end(), [](float w) { return w > 0; })) {
    o.jaw.resize(n);
    for (size_t i = 0; i < n; ++i)
      o.jaw[i] = jaw[o.source[i]];
  }
}

// An eyeball's pupil vertices: those drawn with a material named "...pupil..." (object order).
std::vector<uint32_t> pupilVertices(const Face& face, const Object& obj) {
  std::vector<uint8_t> pupil(obj.positions.size(), 0);
  for (const Submesh& s : obj.submeshes) {
    if (s.material < 0) continue;
    std::string name = face.materials[static_cast<size_t>(s.material)].name;
    std::transform(name.begin(), name.end(), name.begin(), [](char c) {
      return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    });
    if (name.find("pupil") == std::string::npos) continue;
    for (uint32_t i = s.first_index; i < s.first_index + s.index_count; ++i)
      pupil[obj.indices[i]] = 1;
  }
  std::vector<uint32_t> out;
  for (uint32_t v = 0; v < pupil.size(); ++v) {
    if (pupil[v]) out.push_back(v);
  }
  return out;
}

// The tongue: tip, body and the border on the vertex's side, weighted along the tongue's length
// and width.
void bindTongue(const Rig& rig, const Object& obj, ObjectRig& o) {
  o.motion = ObjectMotion::tongue;
  const size_t n = obj.positions.size();
  const glm::vec3 tip = rigPoint(rig, {6, 1}), body = rigPoint(rig, {6, 2});
  const glm::vec3 axis = tip - body;
  const float len2 = glm::dot(axis, axis);
  std::vector<std::array<uint8_t, 3>> corner(n);
  std::vector<std::array<float, 3>> weight(n);
  for (size_t v = 0; v < n; ++v) {
    const glm::vec3 p = obj.positions[v];
    const float t = len2 > 0 ? std::clamp(glm::dot(p - body, axis) / len2, -1.0f, 1.0f) : 0;
    const float w_tip = smoothstep01(t);
    const float w_body = 1.0f - smoothstep01(std::fabs(t) * 0.7f) - w_tip * 0.5f;
    const float side = std::clamp((p.x - body.x) / rig.tongue_half_width, -1.0f, 1.0f);
    const bool left = side >= 0;
    corner[v] = {
        static_cast<uint8_t>(rigPointIndex({6, 1})), static_cast<uint8_t>(rigPointIndex({6, 2})),
        static_cast<uint8_t>(rigPointIndex(left ? FeaturePointId{6, 3} : FeaturePointId{6, 4}))};
    weight[v] = {w_tip, std::max(0.0f, w_body), side * side};
  }
  makeRuns(o, corner, weight, obj);
  o.jaw.assign(n, 1.0f);  // the tongue lies on the jaw's floor: it turns whole
}

// How object `oi` moves, with its vertices in rig order.
ObjectRig objectRig(const Face& face, size_t oi, const Rig& rig,
                    const std::vector<ProjectedTriangle>& upper,
                    const std::vector<ProjectedTriangle>& lower) {
  const Object& obj = face.objects[oi];
  ObjectRig o;
  o.object = static_cast<int>(oi);
  const ObjectKind k = obj.kind;
  if (isPropagated(k)) {
    bindPropagated(rig, obj, upper, lower, o);
  } else if (k == ObjectKind::eyeball_l || k == ObjectKind::eyeball_r) {
    o.motion = ObjectMotion::eyeball;
    o.side = k == ObjectKind::eyeball_l ? 0 : 1;
    o.pupil_vertices = pupilVertices(face, obj);  // object order; made rig order below
  } else if (k == ObjectKind::lid_upper_l || k == ObjectKind::lid_upper_r ||
             k == ObjectKind::lid_lower_l || k == ObjectKind::lid_lower_r) {
    o.motion = ObjectMotion::eyelid;
    o.side = (k == ObjectKind::lid_upper_l || k == ObjectKind::lid_lower_l) ? 0 : 1;
    o.upper_lid = k == ObjectKind::lid_upper_l || k == ObjectKind::lid_upper_r;
    // The whole lid turns as a cap about the eyeball's centre (deform.cpp): a stretched lid
    // would cut inside the eyeball and vanish, a turned one stays on its sphere.
  } else if (k == ObjectKind::teeth_lower) {
    o.motion = ObjectMotion::jaw;
  } else if (k == ObjectKind::tongue && rig.tongue_half_width > 0 && hasPoint(face, {6, 1}) &&
             hasPoint(face, {6, 2})) {
    bindTongue(rig, obj, o);
  } else {
    o.motion = k == ObjectKind::tongue ? ObjectMotion::jaw : ObjectMotion::fixed;
  }
  reorder(o, obj);
  if (o.motion == ObjectMotion::eyeball) {
    std::vector<uint32_t> rig_of(obj.positions.size());
    for (uint32_t i = 0; i < rig_of.size(); ++i)
      rig_of[o.source[i]] = i;
    for (uint32_t& v : o.pupil_vertices)
      v = rig_of[v];
  }
  return o;
}

// The jaw's hinge. The temporomandibular joints sit just in front of the ears at the height of
// their attachment to the head, so the hinge's height is the mean height of the ear's contact
// points 10.7–10.10 (at least half an MNS0 above the chin 2.1, for a face that puts its ears
// low), and its depth theirs. A cartoon head is shallow, though: its ears often sit nearly
// straight above the chin, and a turn about them would swing the chin back more than down (on
// olli a turn could not lower it 6 mm). So the hinge goes back, where needed, until the chin lies
// at least 45° below it: the chin's arc then starts at least as much down as back, as a person's
// does. The axis runs left–right (+x) through this point.
glm::vec3 jawHinge(const Rig& rig) {
  const glm::vec3 chin = rigPoint(rig, {2, 1});
  float y = 0, z = 0;
  for (uint8_t i = 7; i <= 10; ++i) {
    y += rigPoint(rig, {10, i}).y / 4.0f;
    z += rigPoint(rig, {10, i}).z / 4.0f;
  }
  y = std::max(y, chin.y + static_cast<float>(0.5 * rig.units.mns0));
  z = std::min(z, chin.z - (y - chin.y));
  return {chin.x, y, z};
}

// How much of the jaw's turn each rig point takes: that of the object it lies on (lips by their
// side, the tongue and lower teeth whole, fixed objects nothing).
void bindJawPoints(const Face& face, Rig& rig) {
  for (size_t p = 0; p < static_cast<size_t>(kRigPointCount); ++p) {
    const int owner = p < face.point_object.size() ? face.point_object[p] : -1;
    const ObjectKind k =
        owner >= 0 ? face.objects[static_cast<size_t>(owner)].kind : ObjectKind::skin;
    float w = 0;
    if (k == ObjectKind::tongue || k == ObjectKind::teeth_lower) {
      w = 1;
    } else if (isPropagated(k)) {
      w = jawWeight(rig, rig.points[p], lipSideOf(k));
    }
    rig.jaw_point_weight[p] = w;
  }
}

}  // namespace

float jawWeight(const Rig& rig, glm::vec3 p, LipSide lip) {
  const std::vector<glm::vec2>& line = rig.mouth_line;
  if (line.size() < 2) return 0;
  const glm::vec2 q = rig.projection(p);
  // > 0 under the mouth line (flat beyond its ends, the jaw corners)
  float s = mouthLineHeight(line, q.x) - q.y;
  const float mid = rig.projection(rigPoint(rig, {2, 1})).x;
  const float c0 = rig.projection(rigPoint(rig, {8, 3})).x;
  const float c1 = rig.projection(rigPoint(rig, {8, 4})).x;
  const bool low_side = q.x < mid;
  const float corner = low_side ? std::min(c0, c1) : std::max(c0, c1);
  const float end = low_side ? line.front().x : line.back().x;
  // Between the corners the lips' slit parts the jaw from the upper face: all or nothing there.
  // About each corner a fan fades it from the jaw to the cheek: 1 under the line's continuation,
  // 0 over it, the turn spread over ±45° and, so that the ring of skin about the corner does not
  // step, over at least a quarter of the mouth's width at the corner itself (narrowing inside the
  // mouth to the slit's step as far inside the corner). Past the jaw corner the band stays as high
  // as it is there, so that the projection's angle, which turns fast near the cylinder's axis under
  // the chin, does not matter.
  const float beyond = low_side ? corner - q.x : q.x - corner;
  const float r0 = 0.25f * std::fabs(c1 - c0);
  const float span = std::fabs(end - corner);
  const float out = std::min(beyond, span);
  const float reach = beyond >= 0 ? std::sqrt(out * out + r0 * r0) : std::max(r0 + beyond, 0.0f);
  if (lip == LipSide::lower) s = std::max(s, 0.0f);
  if (lip == LipSide::upper) s = std::min(s, 0.0f);
  constexpr float kFan = 1.0f;  // the fan's half-angle, atan(kFan): 45°
  float vertical;
  if (reach <= 0) {
    if (lip == LipSide::lower) {
      vertical = 1;
    } else if (lip == LipSide::upper) {
      vertical = 0;
    } else {
      vertical = s > 0 ? 1.0f : s < 0 ? 0.0f : 0.5f;
    }
  } else {
    vertical = smoothstep01(0.5f * (std::clamp(s / (kFan * reach), -1.0f, 1.0f) + 1.0f));
    // The lips meet the slit's all or nothing smoothly too: from a half at the corner.
    const float inside = std::min(reach / r0, 1.0f);
    if (lip == LipSide::upper) vertical *= inside;
    if (lip == LipSide::lower) vertical = 1 - (1 - vertical) * inside;
  }
  // Backwards, in depth: whole in front of the jaw corners 2.13/2.14, nothing at the hinge's
  // depth (nothing turns there anyway), smoothly between.
  const float front = 0.5f * (rigPoint(rig, {2, 13}).z + rigPoint(rig, {2, 14}).z);
  const float back = std::min(rig.jaw_hinge.z, front - static_cast<float>(0.25 * rig.units.es0));
  const float depth = smoothstep01((p.z - back) / (front - back));
  return vertical * depth;
}

bool belowMouthLine(const Rig& rig, glm::vec2 q) {
  const std::vector<glm::vec2>& line = rig.mouth_line;
  if (line.size() < 2 || q.x < line.front().x || q.x > line.back().x) return false;
  return q.y < mouthLineHeight(line, q.x);
}

base::Result<Rig> buildRig(const Face& face) {
  Rig rig;
  if (base::Status s = bindPoints(face, rig); !s) return s.error();
  rig.projection = cylinderProjection(face, rig);
  rig.mouth_line = mouthLine(rig);
  const std::vector<ProjectedTriangle> upper = projected(rig, upperFaceTriangles());
  const std::vector<ProjectedTriangle> lower = projected(rig, lowerFaceTriangles());
  bindEyes(face, rig);
  rig.jaw_hinge = jawHinge(rig);
  bindJawPoints(face, rig);
  for (size_t oi = 0; oi < face.objects.size(); ++oi)
    rig.objects.push_back(objectRig(face, oi, rig, upper, lower));
  return rig;
}

}  // namespace toon::face
