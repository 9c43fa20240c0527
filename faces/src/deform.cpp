// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/deform.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace toon::face {
namespace {

using fap::Fap;
using fap::FeaturePointId;

// What the jaw's translations (thrust_jaw, shift_jaw) carry along through the feature-point
// triangles, and how much of FP 2.1's. open_jaw is not among them: it turns the jaw about its
// hinge, and each vertex takes its share of that turn by its own jaw weight (jawTurn below).
struct Carry {
  FeaturePointId point;
  float factor;
};
constexpr Carry kJawCarry[] = {
    {{2, 3}, 1.0f},   {{2, 8}, 1.0f},   {{2, 9}, 1.0f}, {{2, 10}, 1.0f}, {{2, 11}, 1.0f},
    {{2, 12}, 1.0f},  {{8, 2}, 1.0f},   {{8, 7}, 1.0f}, {{8, 8}, 1.0f},  {{9, 9}, 1.0f},
    {{9, 11}, 1.0f},  {{2, 4}, 0.5f},   {{2, 5}, 0.5f}, {{8, 3}, 0.5f},  {{8, 4}, 0.5f},
    {{2, 13}, 0.25f}, {{2, 14}, 0.25f},
};

float angleOf(const fap::Frame& f, Fap fap) {
  return static_cast<float>(fap::value(f, fap) * fap::kAngleUnit);
}

glm::mat3 rotationX(float a) {
  const float c = std::cos(a), s = std::sin(a);
  return glm::mat3(1, 0, 0, 0, c, s, 0, -s, c);  // columns
}
glm::mat3 rotationY(float a) {
  const float c = std::cos(a), s = std::sin(a);
  return glm::mat3(c, 0, -s, 0, 1, 0, s, 0, c);
}
glm::mat3 rotationZ(float a) {
  const float c = std::cos(a), s = std::sin(a);
  return glm::mat3(c, s, 0, -s, c, 0, 0, 0, 1);
}

// The head's rotation: pitch (down about +X), yaw (toward the left about +Y), roll (toward the
// right about +Z), applied roll first.
glm::mat3 headRotation(const fap::Frame& f) {
  return rotationY(angleOf(f, Fap::head_yaw)) * rotationX(angleOf(f, Fap::head_pitch)) *
         rotationZ(angleOf(f, Fap::head_roll));
}

glm::mat3 eyeRotation(const fap::Frame& f, int side) {
  const Fap yaw = side == 0 ? Fap::yaw_l_eyeball : Fap::yaw_r_eyeball;
  const Fap pitch = side == 0 ? Fap::pitch_l_eyeball : Fap::pitch_r_eyeball;
  return rotationY(angleOf(f, yaw)) * rotationX(angleOf(f, pitch));
}

// The angle (about +X through the eye's centre) that brings the lid's margin point to its
// displaced height on the sphere through it.
float lidAngle(const Rig& rig, const ObjectRig& o, const std::array<glm::vec3, kRigPointCount>& d) {
  const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
  const FeaturePointId id = o.upper_lid
                                ? (o.side == 0 ? FeaturePointId{3, 1} : FeaturePointId{3, 2})
                                : (o.side == 0 ? FeaturePointId{3, 3} : FeaturePointId{3, 4});
  const glm::vec3 m = rig.points[rigPointIndex(id)] - eye.centre;
  const float r = std::sqrt(m.y * m.y + m.z * m.z);
  if (r <= 0) return 0;
  if (d[rigPointIndex(id)].y == 0.0f)
    return 0.0f;  // so that a neutral frame leaves the lid exactly
  const float phi0 = std::atan2(m.y, m.z);
  const float y1 = std::clamp((m.y + d[rigPointIndex(id)].y) / r, -1.0f, 1.0f);
  return phi0 - std::asin(y1);
}

// Pupil dilation as a scale about the pupil's centre in the plane of the pupil.
glm::vec3 dilated(const EyeRig& eye, const glm::vec3& p, float scale) {
  const glm::vec3 n = glm::normalize(eye.pupil_centre - eye.centre);
  const glm::vec3 q = p - eye.pupil_centre;
  const glm::vec3 along = glm::dot(q, n) * n;
  return eye.pupil_centre + along + (q - along) * scale;
}

float pupilScale(const Rig& rig, const fap::Frame& f, int side) {
  const int32_t v = fap::value(f, side == 0 ? Fap::dilate_l_pupil : Fap::dilate_r_pupil);
  // A pupil is about a third of the iris: value × IRISD widens its radius from IRISD0 / 6.
  const double radius = rig.units.irisd0 / 6.0;
  return static_cast<float>(1.0 + v * fap::unitSize(rig.units, fap::Fapu::irisd) / radius);
}

// How far a translation FAP moves its point (value × FAPU; 0 for a unidirectional FAP below 0).
float translationOf(const Rig& rig, const fap::FapInfo& info, int32_t v) {
  if (v == 0 || (info.direction == fap::Direction::unidirectional && v < 0)) return 0.0f;
  return static_cast<float>(v * fap::unitSize(rig.units, info.unit));
}

// The jaw's open_jaw motion for a frame: a turn about the hinge's left–right axis by `angle`,
// then a translation `move` down by what open_jaw asks beyond the turn that brings the chin
// straight under the hinge. (thrust_jaw and shift_jaw are carried through the triangles.)
struct JawMotion {
  float angle = 0;
  glm::mat3 turn{1.0f};
  glm::vec3 move{0.0f};
};

// The angle that lowers FP 2.1 by exactly `drop` on its circle about the hinge: the chin lies at
// angle φ (from +z towards +y) about the hinge, a turn by a brings it to φ − a, so
// ρ·sin(φ − a) = r.y − drop. Past the circle's bottom the rest is `left_over`.
float jawAngle(const Rig& rig, float drop, float& left_over) {
  left_over = 0;
  if (drop <= 0) return 0;
  const glm::vec3 r = rig.points[rigPointIndex({2, 1})] - rig.jaw_hinge;
  const float rho = std::sqrt(r.y * r.y + r.z * r.z);
  const float phi = std::atan2(r.y, r.z);
  const float want = r.y - drop;
  if (rho <= 0) {
    left_over = drop;
    return 0;
  }
  if (want <= -rho) {
    left_over = -rho - want;
    return phi + glm::half_pi<float>();
  }
  return phi - std::asin(want / rho);
}

JawMotion jawMotion(const Rig& rig, const fap::Frame& frame) {
  JawMotion j;
  const fap::FapInfo& open = fap::fapTable()[static_cast<size_t>(fap::fapIndex(Fap::open_jaw))];
  float left_over = 0;
  j.angle = jawAngle(rig, translationOf(rig, open, fap::value(frame, Fap::open_jaw)), left_over);
  if (j.angle != 0) j.turn = rotationX(j.angle);
  j.move.y -= left_over;
  return j;
}

// What the jaw's turn does to a neutral point p: R(p − hinge) + hinge − p.
glm::vec3 turned(const Rig& rig, const JawMotion& j, glm::vec3 p) {
  return j.turn * (p - rig.jaw_hinge) + rig.jaw_hinge - p;
}

// The displacements the feature-point triangles carry: every translation FAP but open_jaw, the
// jaw's translations carried by kJawCarry, the tongue's roll, the glabella. The jaw's turn is
// added per vertex, by its jaw weight, so it is not in them.
std::array<glm::vec3, kRigPointCount> carriedDisplacements(const Rig& rig, const fap::Frame& frame,
                                                           const JawMotion& jaw_motion) {
  std::array<glm::vec3, kRigPointCount> d{};
  const auto table = fap::fapTable();
  for (size_t i = 2; i < fap::kFapCount; ++i) {
    const fap::FapInfo& info = table[i];
    if (info.motion != fap::Motion::translation || info.fap == Fap::open_jaw) continue;
    const float amount = translationOf(rig, info, frame.values[i]);
    if (amount == 0.0f) continue;
    d[rig.fap_point[i]] += amount * glm::vec3(info.axis[0], info.axis[1], info.axis[2]);
  }
  d[rigPointIndex({2, 1})] += jaw_motion.move;
  const glm::vec3 jaw = d[rigPointIndex({2, 1})];
  for (const Carry& c : kJawCarry)
    d[rigPointIndex(c.point)] += c.factor * jaw;
  const int32_t roll = fap::value(frame, Fap::tongue_roll);
  if (roll > 0) {
    const float lift = std::sin(static_cast<float>(roll * fap::kAngleUnit)) * rig.tongue_half_width;
    d[rigPointIndex({6, 3})].y += lift;
    d[rigPointIndex({6, 4})].y += lift;
  }
  for (FeaturePointId id : kGlabellaCorners)
    d[rigPointIndex(kGlabella)] += d[rigPointIndex(id)] / 4.0f;
  return d;
}

// out[i] += w[i]·(a·rest[i] + b) over plain floats, so that it vectorises: a vertex's share of
// the jaw's turn, (R − I)(p − hinge), already turned with the head.
void addJawTurn(const ObjectRig& o, const glm::mat3& a, glm::vec3 b, std::vector<glm::vec3>& out) {
  const float* __restrict rest = &o.rest[0].x;
  const float* __restrict w = o.jaw.data();
  float* __restrict dst = &out[0].x;
  const int n = static_cast<int>(o.jaw.size());
  const float m00 = a[0][0], m01 = a[0][1], m02 = a[0][2], m10 = a[1][0], m11 = a[1][1];
  const float m12 = a[1][2], m20 = a[2][0], m21 = a[2][1], m22 = a[2][2];
  const float bx = b.x, by = b.y, bz = b.z;
  for (int i = 0; i < n; ++i) {
    const float x = rest[3 * i], y = rest[3 * i + 1], z = rest[3 * i + 2], k = w[i];
    dst[3 * i + 0] += k * (m00 * x + m10 * y + m20 * z + bx);
    dst[3 * i + 1] += k * (m01 * x + m11 * y + m21 * z + by);
    dst[3 * i + 2] += k * (m02 * x + m12 * y + m22 * z + bz);
  }
}

// The head's rigid motion, p ↦ m·p + t, applied to every vertex as it is written.
struct Rigid {
  glm::mat3 m{1.0f};
  glm::vec3 t{0.0f};
  bool identity = true;
};

// One run: head(rest + offset + w0·a + w1·b + w2·c) for its vertices. The triangle's
// displacements are constants of the run, held in plain floats, and nothing aliases, so the
// compiler vectorises the loop. Since the head turns rigidly,
// m·(rest + offset + Σ w·d) + t = m·rest + (m·offset + t) + Σ w·(m·d).
void propagateRun(const ObjectRig& o, const Run& run, glm::vec3 a, glm::vec3 b, glm::vec3 c,
                  glm::vec3 offset, const Rigid& head, std::vector<glm::vec3>& out) {
  const float* __restrict rest = &o.rest[run.first].x;
  const float* __restrict w0 = o.w0.data() + run.first;
  const float* __restrict w1 = o.w1.data() + run.first;
  const float* __restrict w2 = o.w2.data() + run.first;
  float* __restrict dst = &out[run.first].x;
  const int n = static_cast<int>(run.count);
  const glm::mat3& m = head.m;
  const glm::vec3 ma = m * a, mb = m * b, mc = m * c, t = head.t + m * offset;
  const float ax = ma.x, ay = ma.y, az = ma.z, bx = mb.x, by = mb.y, bz = mb.z;
  const float cx = mc.x, cy = mc.y, cz = mc.z, tx = t.x, ty = t.y, tz = t.z;
  if (head.identity) {
    for (int i = 0; i < n; ++i) {
      const float u = w0[i], v = w1[i], w = w2[i];
      dst[3 * i + 0] = rest[3 * i + 0] + tx + u * ax + v * bx + w * cx;
      dst[3 * i + 1] = rest[3 * i + 1] + ty + u * ay + v * by + w * cy;
      dst[3 * i + 2] = rest[3 * i + 2] + tz + u * az + v * bz + w * cz;
    }
    return;
  }
  const float m00 = m[0][0], m01 = m[0][1], m02 = m[0][2], m10 = m[1][0], m11 = m[1][1];
  const float m12 = m[1][2], m20 = m[2][0], m21 = m[2][1], m22 = m[2][2];
  for (int i = 0; i < n; ++i) {
    const float x = rest[3 * i], y = rest[3 * i + 1], z = rest[3 * i + 2];
    const float u = w0[i], v = w1[i], w = w2[i];
    dst[3 * i + 0] = m00 * x + m10 * y + m20 * z + tx + u * ax + v * bx + w * cx;
    dst[3 * i + 1] = m01 * x + m11 * y + m21 * z + ty + u * ay + v * by + w * cy;
    dst[3 * i + 2] = m02 * x + m12 * y + m22 * z + tz + u * az + v * bz + w * cz;
  }
}

// dst = m·src + t for every point, over plain floats so that it vectorises.
void rigidCopy(const glm::mat3& m, glm::vec3 t, const glm::vec3* src, size_t count,
               glm::vec3* dst) {
  const float* __restrict p = &src->x;
  float* __restrict q = &dst->x;
  const int n = static_cast<int>(count);
  const float m00 = m[0][0], m01 = m[0][1], m02 = m[0][2], m10 = m[1][0], m11 = m[1][1];
  const float m12 = m[1][2], m20 = m[2][0], m21 = m[2][1], m22 = m[2][2];
  const float tx = t.x, ty = t.y, tz = t.z;
  for (int i = 0; i < n; ++i) {
    const float x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
    q[3 * i + 0] = m00 * x + m10 * y + m20 * z + tx;
    q[3 * i + 1] = m01 * x + m11 * y + m21 * z + ty;
    q[3 * i + 2] = m02 * x + m12 * y + m22 * z + tz;
  }
}

void rigidCopy(const glm::mat3& m, glm::vec3 t, const std::vector<glm::vec3>& src,
               std::vector<glm::vec3>& dst) {
  rigidCopy(m, t, src.data(), src.size(), dst.data());
}

// A rigid object's positions m·rest + t and normals m·n; an exact copy where `copy` says the
// transform is the identity, so that a neutral frame gives the rest pose back bit for bit.
void moveRigidly(const glm::mat3& m, glm::vec3 t, bool copy, const ObjectRig& o,
                 std::vector<glm::vec3>& out, std::vector<glm::vec3>* nrm) {
  if (copy) {
    std::copy(o.rest.begin(), o.rest.end(), out.begin());
    if (nrm) std::copy(o.rest_normals.begin(), o.rest_normals.end(), nrm->begin());
    return;
  }
  rigidCopy(m, t, o.rest, out);
  if (nrm) rigidCopy(m, glm::vec3(0), o.rest_normals, *nrm);
}

}  // namespace

Pose restPose(const Rig& rig) {
  Pose pose;
  for (const ObjectRig& o : rig.objects) {
    pose.positions.push_back(o.rest);
    pose.normals.push_back(o.rest_normals);
  }
  return pose;
}

std::array<glm::vec3, kRigPointCount> featureDisplacements(const Rig& rig,
                                                           const fap::Frame& frame) {
  const JawMotion jaw = jawMotion(rig, frame);
  std::array<glm::vec3, kRigPointCount> d = carriedDisplacements(rig, frame, jaw);
  if (jaw.angle != 0) {
    for (size_t p = 0; p < d.size(); ++p) {
      if (rig.jaw_point_weight[p] > 0)
        d[p] += rig.jaw_point_weight[p] * turned(rig, jaw, rig.points[p]);
    }
  }
  return d;
}

bool poseFits(const Rig& rig, const Pose& pose) {
  if (pose.positions.size() != rig.objects.size() || pose.normals.size() != rig.objects.size())
    return false;
  for (size_t o = 0; o < rig.objects.size(); ++o) {
    const size_t n = rig.objects[o].rest.size();
    if (pose.positions[o].size() != n || pose.normals[o].size() != n) return false;
  }
  return true;
}

void deform(const Rig& rig, const fap::Frame& frame, Pose& pose, bool normals) {
  assert(poseFits(rig, pose) && "deform: the pose is not sized for this rig (use restPose)");
  const JawMotion jaw_motion = jawMotion(rig, frame);
  const std::array<glm::vec3, kRigPointCount> d = carriedDisplacements(rig, frame, jaw_motion);
  const glm::vec3 jaw = d[rigPointIndex({2, 1})];
  Rigid head;
  head.m = headRotation(frame);
  head.identity = head.m == glm::mat3(1.0f);
  head.t = rig.head_pivot - head.m * rig.head_pivot;
  for (size_t oi = 0; oi < rig.objects.size(); ++oi) {
    const ObjectRig& o = rig.objects[oi];
    std::vector<glm::vec3>& out = pose.positions[oi];
    std::vector<glm::vec3>& nrm = pose.normals[oi];
    switch (o.motion) {
      case ObjectMotion::propagated:
      case ObjectMotion::tongue: {
        const glm::vec3 offset = o.motion == ObjectMotion::tongue ? jaw : glm::vec3(0);
        for (const Run& run : o.runs) {
          if (run.point[0] == kNoPoint && head.identity && offset == glm::vec3(0)) {
            std::copy_n(o.rest.begin() + run.first, run.count, out.begin() + run.first);
          } else if (run.point[0] == kNoPoint) {  // still vertices: only the rigid motion
            rigidCopy(head.m, head.m * offset + head.t, o.rest.data() + run.first, run.count,
                      out.data() + run.first);
          } else {
            propagateRun(o, run, d[run.point[0]], d[run.point[1]], d[run.point[2]], offset, head,
                         out);
          }
        }
        if (jaw_motion.angle != 0 && !o.jaw.empty()) {
          // head·(R − I)(p − hinge) = A·p + b
          const glm::mat3 a = head.m * (jaw_motion.turn - glm::mat3(1.0f));
          addJawTurn(o, a, -(a * rig.jaw_hinge), out);
        }
        if (normals) deformedNormals(o, out, head.m, nrm);
        break;
      }
      case ObjectMotion::eyeball: {
        // head(move + r·(p − centre)) as one rigid transform; then the pupil dilates if asked.
        const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
        const glm::mat3 r = eyeRotation(frame, o.side);
        const float thrust = static_cast<float>(
            fap::value(frame, o.side == 0 ? Fap::thrust_l_eyeball : Fap::thrust_r_eyeball) *
            fap::unitSize(rig.units, fap::Fapu::es));
        const float scale = pupilScale(rig, frame, o.side);
        const glm::vec3 move = eye.centre + glm::vec3(0, 0, thrust);
        const glm::mat3 m = head.m * r;
        const glm::vec3 t = head.m * (move - r * eye.centre) + head.t;
        moveRigidly(m, t, head.identity && r == glm::mat3(1.0f) && thrust == 0.0f, o, out,
                    normals ? &nrm : nullptr);
        if (scale != 1.0f) {
          for (uint32_t i : o.pupil_vertices)
            out[i] = m * dilated(eye, o.rest[i], scale) + t;
        }
        break;
      }
      case ObjectMotion::eyelid: {
        const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
        const float angle = lidAngle(rig, o, d);
        if (angle == 0.0f) {
          moveRigidly(head.m, head.t, head.identity, o, out, normals ? &nrm : nullptr);
          break;
        }
        // The lid turns whole about the eyeball's centre, then with the head: one rigid motion.
        const glm::mat3 r = rotationX(angle);
        const glm::mat3 m = head.m * r;
        moveRigidly(m, head.m * (eye.centre - r * eye.centre) + head.t, false, o, out,
                    normals ? &nrm : nullptr);
        break;
      }
      case ObjectMotion::jaw: {
        // head(R(p − hinge) + hinge + jaw)
        const glm::mat3& r = jaw_motion.turn;
        moveRigidly(head.m * r, head.m * (rig.jaw_hinge - r * rig.jaw_hinge + jaw) + head.t, false,
                    o, out, normals ? &nrm : nullptr);
        break;
      }
      case ObjectMotion::fixed:
        moveRigidly(head.m, head.t, head.identity, o, out, normals ? &nrm : nullptr);
        break;
    }
  }
}

void rigidMotions(const Rig& rig, const fap::Frame& frame, std::vector<RigidMotion>& objects,
                  RigidMotion& head) {
  assert(objects.size() == rig.objects.size() && "one motion per rig object");
  const std::array<glm::vec3, kRigPointCount> d = featureDisplacements(rig, frame);
  head.rotation = headRotation(frame);
  head.translation = rig.head_pivot - head.rotation * rig.head_pivot;
  for (size_t oi = 0; oi < rig.objects.size(); ++oi) {
    const ObjectRig& o = rig.objects[oi];
    RigidMotion& out = objects[oi];
    out = RigidMotion{};
    if (o.motion == ObjectMotion::eyeball) {
      const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
      const float thrust = static_cast<float>(
          fap::value(frame, o.side == 0 ? Fap::thrust_l_eyeball : Fap::thrust_r_eyeball) *
          fap::unitSize(rig.units, fap::Fapu::es));
      out.rotation = eyeRotation(frame, o.side);
      out.translation = eye.centre + glm::vec3(0, 0, thrust) - out.rotation * eye.centre;
    } else if (o.motion == ObjectMotion::eyelid) {
      const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
      out.rotation = rotationX(lidAngle(rig, o, d));
      out.translation = eye.centre - out.rotation * eye.centre;
    }
  }
}

void deformReference(const Rig& rig, const fap::Frame& frame, Pose& pose) {
  assert(poseFits(rig, pose) && "deformReference: the pose is not sized for this rig");
  // Rotations as glm builds them from axis and angle.
  const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  auto turn = [](float angle, glm::vec3 axis) {
    return glm::mat3(glm::rotate(glm::mat4(1.0f), angle, axis));
  };
  // The jaw's angle found by bisection: the smallest turn about the hinge's +x axis that lowers
  // FP 2.1 by open_jaw's amount, or the quarter turn to the bottom of its circle and the rest as
  // a translation down.
  const glm::vec3 hinge = rig.jaw_hinge;
  const glm::vec3 chin = rig.points[rigPointIndex({2, 1})];
  const int32_t open = fap::value(frame, Fap::open_jaw);
  const double drop = open > 0 ? open * fap::unitSize(rig.units, fap::Fapu::mns) : 0.0;
  float jaw_angle = 0;
  if (drop > 0) {
    const glm::dvec3 r(chin - hinge);
    auto lowered = [&](double a) {
      return r.y - (glm::dmat3(turn(static_cast<float>(a), x)) * r).y;
    };
    double lo = 0;
    double hi =
        static_cast<double>(std::atan2(chin.z - hinge.z, hinge.y - chin.y));  // straight under
    if (lowered(hi) <= drop) {
      jaw_angle = static_cast<float>(hi);  // the rest, a translation down, is in d[2.1] below
    } else {
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (lowered(mid) < drop ? lo : hi) = mid;
      }
      jaw_angle = static_cast<float>(0.5 * (lo + hi));
    }
  }
  const glm::mat3 jaw_turn = turn(jaw_angle, x);
  // The triangles carry what the rig points do less their share of the jaw's turn.
  std::array<glm::vec3, kRigPointCount> d = featureDisplacements(rig, frame);
  if (jaw_angle != 0) {
    for (size_t k = 0; k < d.size(); ++k)
      d[k] -=
          rig.jaw_point_weight[k] * (hinge + jaw_turn * (rig.points[k] - hinge) - rig.points[k]);
  }
  const glm::vec3 jaw = d[rigPointIndex({2, 1})];
  const glm::mat3 head = turn(angleOf(frame, Fap::head_yaw), y) *
                         turn(angleOf(frame, Fap::head_pitch), x) *
                         turn(angleOf(frame, Fap::head_roll), z);
  for (size_t oi = 0; oi < rig.objects.size(); ++oi) {
    const ObjectRig& o = rig.objects[oi];
    std::vector<glm::vec3>& out = pose.positions[oi];
    for (size_t i = 0; i < o.rest.size(); ++i) {
      glm::vec3 p = o.rest[i];
      switch (o.motion) {
        case ObjectMotion::propagated:
        case ObjectMotion::tongue: {
          const Run* mine = nullptr;
          for (const Run& run : o.runs) {
            if (i >= run.first && i < run.first + run.count) mine = &run;
          }
          if (mine != nullptr && mine->point[0] != kNoPoint) {
            p += o.w0[i] * d[mine->point[0]] + o.w1[i] * d[mine->point[1]] +
                 o.w2[i] * d[mine->point[2]];
          }
          if (o.motion == ObjectMotion::tongue) p += jaw;
          if (!o.jaw.empty() && jaw_angle != 0) {
            const glm::vec3 at = o.rest[i];
            p += o.jaw[i] * (hinge + jaw_turn * (at - hinge) - at);
          }
          break;
        }
        case ObjectMotion::eyeball: {
          const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
          const Fap yaw = o.side == 0 ? Fap::yaw_l_eyeball : Fap::yaw_r_eyeball;
          const Fap pitch = o.side == 0 ? Fap::pitch_l_eyeball : Fap::pitch_r_eyeball;
          const glm::mat3 r = turn(angleOf(frame, yaw), y) * turn(angleOf(frame, pitch), x);
          const float scale = pupilScale(rig, frame, o.side);
          if (scale != 1.0f && std::find(o.pupil_vertices.begin(), o.pupil_vertices.end(), i) !=
                                   o.pupil_vertices.end()) {
            p = dilated(eye, p, scale);
          }
          const double thrust =
              fap::value(frame, o.side == 0 ? Fap::thrust_l_eyeball : Fap::thrust_r_eyeball) *
              fap::unitSize(rig.units, fap::Fapu::es);
          p = eye.centre + r * (p - eye.centre) + glm::vec3(0, 0, static_cast<float>(thrust));
          break;
        }
        case ObjectMotion::eyelid: {
          const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
          p = eye.centre + turn(lidAngle(rig, o, d), x) * (p - eye.centre);
          break;
        }
        case ObjectMotion::jaw:
          p = hinge + jaw_turn * (p - hinge) + jaw;
          break;
        case ObjectMotion::fixed:
          break;
      }
      out[i] = rig.head_pivot + head * (p - rig.head_pivot);
    }
  }
}

void deformedNormals(const ObjectRig& o, const std::vector<glm::vec3>& pos, const glm::mat3& m,
                     std::vector<glm::vec3>& out) {
  std::fill(out.begin(), out.end(), glm::vec3(0));
  const size_t nt = o.indices.size() / 3;
  const uint32_t* idx = o.indices.data();
  for (size_t t = 0; t < nt; ++t) {
    const uint32_t a = idx[3 * t], b = idx[3 * t + 1], c = idx[3 * t + 2];
    const glm::vec3 change =
        glm::cross(pos[b] - pos[a], pos[c] - pos[a]) - m * o.rest_face_normals[t];
    out[a] += change;
    out[b] += change;
    out[c] += change;
  }
  for (size_t i = 0; i < out.size(); ++i) {
    const glm::vec3 n = m * o.rest_normals[i] + out[i] * o.inv_area[i];
    const float l2 = glm::dot(n, n);
    out[i] = l2 > 0 ? n * (1.0f / std::sqrt(l2)) : m * o.rest_normals[i];
  }
}

}  // namespace toon::face
