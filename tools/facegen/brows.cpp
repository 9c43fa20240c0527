// facegen: a brow, a flattened tube along an arch above the eye.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "maker.h"

#include <cmath>
#include <utility>

namespace toon::facegen {

void Maker::addBrow(int side) {
  const float sx = side == 0 ? 1.0f : -1.0f;
  const std::string L = side == 0 ? "L" : "R";
  {
    Builder b;
    auto curve = [&](float s) {  // s: 0 inner end, 1 outer end
      const float x = sx * (q.eye_spacing - 0.5f * q.brow_width + s * q.brow_width);
      const float y =
          q.brow_height + q.brow_arch * std::sin(kPi * (0.3f + 0.7f * s)) - 0.3f * q.brow_arch;
      float th = 0, ph = 0;
      skinFront(q, x, y, &th, &ph);
      return std::make_pair(skinAt(q, th, ph), skinNormal(q, th, ph));
    };
    b.grid(
        res(6), res(12),
        [&](float v, float u) {  // grid u: around (closed), grid v: along
          auto [pt, n] = curve(u);
          const float taper = 0.35f + 0.65f * std::sin(kPi * (0.15f + 0.85f * u));
          const float a = v * 2 * kPi;
          const vec3 up = glm::normalize(vec3(0, 1, 0) - glm::dot(vec3(0, 1, 0), n) * n);
          return pt + n * (0.35f * q.brow_thickness * taper * (1 + std::cos(a)) * 0.5f + 0.0015f) +
                 up * (q.brow_thickness * taper * std::sin(a));
        },
        m_brow, true);
    const std::string name = "brow." + L;
    addObject(f, b.object(name));
    const Object& brow = f.objects.back();
    const std::string in = side == 0 ? "4.1" : "4.2", top = side == 0 ? "4.3" : "4.4",
                      out = side == 0 ? "4.5" : "4.6";
    fp[in] = snap(brow, curve(0.02f).first + vec3(0, q.brow_thickness, 0));
    fp[top] = snap(brow, curve(0.55f).first + vec3(0, q.brow_thickness, 0));
    fp[out] = snap(brow, curve(0.98f).first + vec3(0, q.brow_thickness, 0));
    owner[in] = owner[top] = owner[out] = name;
  }
}

}  // namespace toon::facegen
