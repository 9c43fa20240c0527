// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/deform.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace toon::face {
namespace {

using fap::Fap;
using fap::FeaturePointId;

// What the jaw carries along, and how much of the jaw's motion (FP 2.1's).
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

// Normals of a deformed object: the authored normal turned by the change of the triangle normals,
// so seams and smoothing groups survive and a rest pose gives back the authored normals.
void deformedNormals(const ObjectRig& o, const std::vector<glm::vec3>& pos,
                     std::vector<glm::vec3>& out) {
  for (glm::vec3& n : out)
    n = glm::vec3(0);
  const size_t nt = o.indices.size();
  for (size_t t = 0; t + 2 < nt; t += 3) {
    const uint32_t a = o.indices[t], b = o.indices[t + 1], c = o.indices[t + 2];
    const glm::vec3 now = glm::cross(pos[b] - pos[a], pos[c] - pos[a]);
    const glm::vec3 before = glm::cross(o.rest[b] - o.rest[a], o.rest[c] - o.rest[a]);
    const glm::vec3 change = now - before;
    out[a] += change;
    out[b] += change;
    out[c] += change;
  }
  // change sums are area-weighted differences; scale them by the rest area around each vertex.
  for (size_t i = 0; i < out.size(); ++i) {
    const float len = glm::length(o.area_normal[i]);
    const glm::vec3 n = o.rest_normals[i] + (len > 0 ? out[i] / len : glm::vec3(0));
    const float l = glm::length(n);
    out[i] = l > 0 ? n / l : o.rest_normals[i];
  }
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
  std::array<glm::vec3, kRigPointCount> d{};
  const auto table = fap::fapTable();
  for (size_t i = 2; i < fap::kFapCount; ++i) {
    const fap::FapInfo& info = table[i];
    const int32_t v = frame.values[i];
    if (v == 0 || info.motion != fap::Motion::translation) continue;
    if (info.direction == fap::Direction::unidirectional && v < 0) continue;
    const auto amount = static_cast<float>(v * fap::unitSize(rig.units, info.unit));
    d[rigPointIndex(info.point)] += amount * glm::vec3(info.axis[0], info.axis[1], info.axis[2]);
  }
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

void deform(const Rig& rig, const fap::Frame& frame, Pose& pose, bool normals) {
  const std::array<glm::vec3, kRigPointCount> d = featureDisplacements(rig, frame);
  const glm::vec3 jaw = d[rigPointIndex({2, 1})];
  const glm::mat3 head = headRotation(frame);
  const bool head_turns = head != glm::mat3(1.0f);
  for (size_t oi = 0; oi < rig.objects.size(); ++oi) {
    const ObjectRig& o = rig.objects[oi];
    std::vector<glm::vec3>& out = pose.positions[oi];
    std::vector<glm::vec3>& nrm = pose.normals[oi];
    const size_t n = o.rest.size();
    switch (o.motion) {
      case ObjectMotion::propagated:
      case ObjectMotion::tongue: {
        const glm::vec3 offset = o.motion == ObjectMotion::tongue ? jaw : glm::vec3(0);
        const float* rest = &o.rest[0].x;
        float* dst = &out[0].x;
        for (const Run& run : o.runs) {
          const uint32_t end = run.first + run.count;
          if (run.point[0] == kNoPoint) {
            for (uint32_t i = run.first; i < end; ++i)
              out[i] = o.rest[i] + offset;
            continue;
          }
          // The triangle's three displacements are constants of the run: this loop vectorises.
          const glm::vec3 a = d[run.point[0]], b = d[run.point[1]], c = d[run.point[2]];
          const float* w0 = o.w0.data();
          const float* w1 = o.w1.data();
          const float* w2 = o.w2.data();
          for (uint32_t i = run.first; i < end; ++i) {
            dst[3 * i + 0] = rest[3 * i + 0] + offset.x + w0[i] * a.x + w1[i] * b.x + w2[i] * c.x;
            dst[3 * i + 1] = rest[3 * i + 1] + offset.y + w0[i] * a.y + w1[i] * b.y + w2[i] * c.y;
            dst[3 * i + 2] = rest[3 * i + 2] + offset.z + w0[i] * a.z + w1[i] * b.z + w2[i] * c.z;
          }
        }
        if (normals) deformedNormals(o, out, nrm);
        break;
      }
      case ObjectMotion::eyeball: {
        const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
        const glm::mat3 r = eyeRotation(frame, o.side);
        const float thrust = static_cast<float>(
            fap::value(frame, o.side == 0 ? Fap::thrust_l_eyeball : Fap::thrust_r_eyeball) *
            fap::unitSize(rig.units, fap::Fapu::es));
        const float scale = pupilScale(rig, frame, o.side);
        const glm::vec3 move = eye.centre + glm::vec3(0, 0, thrust);
        if (r == glm::mat3(1.0f) && thrust == 0.0f && scale == 1.0f) {
          std::copy(o.rest.begin(), o.rest.end(), out.begin());
          if (normals) std::copy(o.rest_normals.begin(), o.rest_normals.end(), nrm.begin());
          break;
        }
        for (size_t i = 0; i < n; ++i) {
          const glm::vec3 p =
              o.pupil[i] && scale != 1.0f ? dilated(eye, o.rest[i], scale) : o.rest[i];
          out[i] = move + r * (p - eye.centre);
          if (normals) nrm[i] = r * o.rest_normals[i];
        }
        break;
      }
      case ObjectMotion::eyelid: {
        const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
        const float angle = lidAngle(rig, o, d);
        if (angle == 0.0f) {
          std::copy(o.rest.begin(), o.rest.end(), out.begin());
          if (normals) std::copy(o.rest_normals.begin(), o.rest_normals.end(), nrm.begin());
          break;
        }
        for (size_t i = 0; i < n; ++i) {
          const float a = angle * o.lid_weight[i];
          const float c = std::cos(a), s = std::sin(a);
          const glm::vec3 q = o.rest[i] - eye.centre;
          out[i] = eye.centre + glm::vec3(q.x, q.y * c - q.z * s, q.y * s + q.z * c);
        }
        if (normals) deformedNormals(o, out, nrm);
        break;
      }
      case ObjectMotion::jaw:
        for (size_t i = 0; i < n; ++i)
          out[i] = o.rest[i] + jaw;
        if (normals) std::copy(o.rest_normals.begin(), o.rest_normals.end(), nrm.begin());
        break;
      case ObjectMotion::fixed:
        std::copy(o.rest.begin(), o.rest.end(), out.begin());
        if (normals) std::copy(o.rest_normals.begin(), o.rest_normals.end(), nrm.begin());
        break;
    }
    if (head_turns) {
      for (size_t i = 0; i < n; ++i)
        out[i] = rig.head_pivot + head * (out[i] - rig.head_pivot);
      if (normals) {
        for (size_t i = 0; i < n; ++i)
          nrm[i] = head * nrm[i];
      }
    }
  }
}

void deformReference(const Rig& rig, const fap::Frame& frame, Pose& pose) {
  const std::array<glm::vec3, kRigPointCount> d = featureDisplacements(rig, frame);
  const glm::vec3 jaw = d[rigPointIndex({2, 1})];
  // Rotations as glm builds them from axis and angle.
  const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  auto turn = [](float angle, glm::vec3 axis) {
    return glm::mat3(glm::rotate(glm::mat4(1.0f), angle, axis));
  };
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
          break;
        }
        case ObjectMotion::eyeball: {
          const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
          const Fap yaw = o.side == 0 ? Fap::yaw_l_eyeball : Fap::yaw_r_eyeball;
          const Fap pitch = o.side == 0 ? Fap::pitch_l_eyeball : Fap::pitch_r_eyeball;
          const glm::mat3 r = turn(angleOf(frame, yaw), y) * turn(angleOf(frame, pitch), x);
          const float scale = pupilScale(rig, frame, o.side);
          if (o.pupil[i] && scale != 1.0f) p = dilated(eye, p, scale);
          const double thrust =
              fap::value(frame, o.side == 0 ? Fap::thrust_l_eyeball : Fap::thrust_r_eyeball) *
              fap::unitSize(rig.units, fap::Fapu::es);
          p = eye.centre + r * (p - eye.centre) + glm::vec3(0, 0, static_cast<float>(thrust));
          break;
        }
        case ObjectMotion::eyelid: {
          const EyeRig& eye = rig.eyes[static_cast<size_t>(o.side)];
          p = eye.centre + turn(lidAngle(rig, o, d) * o.lid_weight[i], x) * (p - eye.centre);
          break;
        }
        case ObjectMotion::jaw:
          p += jaw;
          break;
        case ObjectMotion::fixed:
          break;
      }
      out[i] = rig.head_pivot + head * (p - rig.head_pivot);
    }
  }
}

}  // namespace toon::face
