// facegen: the eyes — eyeball (white, iris, pupil), upper and lower lids, eye corners.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "maker.h"

#include <algorithm>
#include <cmath>

namespace toon::facegen {

namespace {

constexpr int kRoundSteps = 24;  // around an eyeball, and along a lid from corner to corner

}  // namespace

Eye Maker::eye(int side) const {
  const float sx = side == 0 ? 1.0f : -1.0f;
  const std::string L = side == 0 ? "L" : "R";
  const vec3 surface = skinFront(q, sx * q.eye_spacing, q.eye_height);
  const vec3 c = surface - vec3(0, 0, q.eye_radius * (1.0f - q.eye_out));
  const float r = q.eye_radius;
  return Eye{side, sx, L, c, r};
}

void Maker::addEyeball(const Eye& this_eye) {
  [[maybe_unused]] const auto& [side, sx, L, c, r] = this_eye;
  // Polar angle a from the forward axis, azimuth b about it.
  auto ball = [&](float a, float b2) {
    return c + r * vec3(std::sin(a) * std::cos(b2), std::sin(a) * std::sin(b2), std::cos(a));
  };
  {
    // Around the axis in as many steps as the lids' margins take from corner to corner (24 or
    // more: no facet shows at 1280x960), so the ball's silhouette is as round as they are (the
    // renderer finds the sphere itself for the iris, the pupil and the shading).
    const int around = std::max(res(8), kRoundSteps);
    Builder b;
    b.grid(
        around, res(3), [&](float u, float v) { return ball(v * q.pupil_angle, u * 2 * kPi); },
        m_pupil, true);
    b.grid(
        around, res(3),
        [&](float u, float v) {
          return ball(q.pupil_angle + v * (q.iris_angle - q.pupil_angle), u * 2 * kPi);
        },
        m_iris, true);
    b.grid(
        around, res(8),
        [&](float u, float v) {
          return ball(q.iris_angle + v * (kPi - q.iris_angle), u * 2 * kPi);
        },
        m_white, true);
    addObject(f, b.object("eye." + L));
    fp[side == 0 ? "3.5" : "3.6"] = c + vec3(0, 0, r);
    owner[side == 0 ? "3.5" : "3.6"] = "eye." + L;
  }
}

void Maker::addLids(const Eye& this_eye) {
  [[maybe_unused]] const auto& [side, sx, L, c, r] = this_eye;
  // Lids: lunes of spheres just outside the eyeball, each between two half great circles
  // through the eye's horizontal axis (X), the margin and the far edge; the lune reaches from
  // corner to corner, the poles ±X. A lid turns about that axis (deform.cpp), so its margin
  // stays a great circle through both corners at every closure: closed, the upper and lower
  // margins lie on one circle from corner to corner, with no eye white left between them.
  // Angle a about X (0 forward, +: up), polar angle k from +X. Neutral: tangent to the iris.
  // The upper lid is a little larger, so where a blink closes it past the lower one it passes
  // outside it; its inner side lies inside the lower one's outer side, so the seam is shut.
  auto lune = [&](float a, float k, float rad) {
    return c + rad * vec3(std::cos(k), std::sin(k) * std::sin(a), std::sin(k) * std::cos(a));
  };
  for (int upper = 1; upper >= 0; --upper) {
    const float sgn = upper ? 1.0f : -1.0f;
    const float margin = sgn * q.iris_angle;
    const float rl = r * (upper ? 1.05f : 1.04f), inner = rl * 0.985f;
    // Far behind the eye: the lid turns as a cap, its far edge stays hidden. The upper lid
    // wraps on over the back and under the lower lid's far edge, so that turned down as far as
    // it closes it still covers the back of the eyeball (seen past an inner corner from aside).
    const float far = upper ? 4.7f : -2.9f;
    Builder b;
    // Around the lid's cross-section: the outer surface from the margin to the far edge, the
    // far rim, the inner surface back, the margin's rim back to the start; dense rows, since
    // a lid turns as a cap and its chords must stay outside the eyeball.
    const int rows = res(12), nv = 2 * rows + 2;
    b.grid(
        std::max(res(10), kRoundSteps), nv,
        [&](float u, float v) {
          const float k = u * kPi;
          const int j = static_cast<int>(std::lround(v * static_cast<float>(nv)));
          if (j <= rows) return lune(margin + (far - margin) * static_cast<float>(j) / rows, k, rl);
          if (j <= 2 * rows + 1) {
            const float t = static_cast<float>(2 * rows + 1 - j) / rows;
            return lune(margin + (far - margin) * t, k, inner);
          }
          return lune(margin, k, rl);
        },
        m_skin);
    if (upper) {
      // The lash line: a thin dark band along the margin, thickest in the middle and fading
      // to the corners — the line a drawn eye has, open or closed.
      b.grid(
          res(6), res(16),
          [&](float v, float u) {  // grid u: around (closed), grid v: along
            const float k = 0.1f + u * (kPi - 0.2f);
            const float a = v * 2 * kPi;
            const float fade = std::pow(std::sin(k), 0.8f);
            const float across = 0.09f * r * fade, out = 0.025f * r * fade;
            const vec3 at = lune(margin + across / rl * (0.4f + 0.6f * std::cos(a)), k, 1.0f);
            return c + (at - c) * (rl + 0.004f * r + out * (1 + std::sin(a)));
          },
          m_lash, true);
    }
    const std::string name = std::string(upper ? "lid.upper." : "lid.lower.") + L;
    addObject(f, b.object(name));
    const std::string id = upper ? (side == 0 ? "3.1" : "3.2") : (side == 0 ? "3.3" : "3.4");
    fp[id] = lune(margin, 0.5f * kPi, rl);
    owner[id] = name;
  }
}

void Maker::addEyeCorners(const Eye& this_eye) {
  [[maybe_unused]] const auto& [side, sx, L, c, r] = this_eye;
  const float wmax = 1.25f;  // the eye corners' azimuth from the front
  auto shell = [&](float e, float w, float rad) {
    return c + rad * vec3(std::cos(e) * std::sin(w), std::sin(e), std::cos(e) * std::cos(w));
  };
  const float rl = r * 1.05f;
  // Eye corners and outer lid points (not moved by FAPs).
  fp[side == 0 ? "3.7" : "3.12"] = shell(0, sx * wmax, rl);
  fp[side == 0 ? "3.11" : "3.8"] = shell(0, -sx * wmax, rl);
  fp[side == 0 ? "3.13" : "3.14"] = shell(1.0f, 0, rl);
  fp[side == 0 ? "3.9" : "3.10"] = shell(-1.0f, 0, rl);
  for (const char* id : {"3.7", "3.12", "3.11", "3.8", "3.13", "3.14", "3.9", "3.10"}) {
    if (fp.count(id) && !owner.count(id)) owner[id] = "skin";
  }
}

}  // namespace toon::facegen
