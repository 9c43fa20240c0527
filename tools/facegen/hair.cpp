// facegen: hair, a cap with a fringe of pointed locks over the forehead, and tufts on the crown.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "maker.h"

#include <algorithm>
#include <cmath>

namespace toon::facegen {

void Maker::addHair() {
  {
    Builder b;
    constexpr float kFringeHalf = 1.0f;  // the fringe spans longitudes ±1 rad
    // How far the fringe hangs at longitude th (rad of latitude), and the share of it there.
    auto fringe = [&](float th, float* window_out) {
      const float window =
          std::fabs(th) < kFringeHalf ? std::sqrt(std::cos(0.5f * kPi * th / kFringeHalf)) : 0;
      if (window_out) *window_out = window;
      if (q.fringe_locks == 0 || window == 0) return 0.0f;
      const float x = (th + kFringeHalf) / (2 * kFringeHalf) * static_cast<float>(q.fringe_locks);
      const float s = std::fabs(2 * (x - std::floor(x)) - 1);  // 0 at a lock's tip, 1 between
      return q.fringe_depth * window * std::pow(1 - s, 1.6f);
    };
    if (q.hair_cap)
      b.grid(
          96, res(5),
          [&](float u, float v) {
            const float th0 = (u - 0.5f) * 2 * kPi;
            // the hairline comes down at the back and sides, stays high at the front; the locks
            // hang from it and sweep sideways toward their tips
            const float front = std::max(0.0f, std::cos(th0));
            float window = 0;
            const float ph_edge =
                0.35f + 0.55f * front * front - 0.5f * (1 - front) - fringe(th0, &window);
            const float th = th0 + q.fringe_sweep * window * (1 - v) * (1 - v);
            const float ph = ph_edge + v * (0.5f * kPi - ph_edge);
            // thin at the edge, full on top; a wavy edge at the back
            const float rise = std::min(1.0f, v / 0.35f);
            const float volume = q.hair_volume * (0.3f + 0.7f * rise * rise * (3 - 2 * rise));
            const float wave = 0.02f * std::sin(6 * th0) * (1 - v) * (1 - window);
            return skinAt(q, th, ph) * (1.0f + volume + wave);
          },
          m_hair, true);
    for (int i = 0; i < q.tufts; ++i) {
      // spread over the crown, leaning outward from the middle and back
      const float spread = q.tufts == 1 ? 0.0f : static_cast<float>(i) / (q.tufts - 1) - 0.5f;
      const float th = 0.9f * spread, ph = 1.2f - 0.15f * std::fabs(spread);
      const vec3 n = skinNormal(q, th, ph);
      const vec3 root = skinAt(q, th, ph) * (1.0f + 0.6f * q.hair_volume);
      const float len = q.tuft_length * (1.0f - 0.3f * std::fabs(spread));
      const vec3 lean = vec3(1.2f * spread, 0, -0.7f) * len;
      auto path = [&](float t) { return root + n * (len * t) + lean * (t * t); };
      b.grid(
          res(8), res(6),
          [&](float u, float v) {
            const vec3 tangent =
                glm::normalize(path(std::min(1.0f, v + 1e-3f)) - path(std::max(0.0f, v - 1e-3f)));
            const vec3 a1 = glm::normalize(glm::cross(tangent, vec3(1, 0, 0)));
            const vec3 a2 = glm::cross(tangent, a1);
            const float radius = 0.28f * len * std::pow(1 - v, 0.9f);
            const float w = u * 2 * kPi;
            return path(v) + radius * (std::cos(w) * a1 + 0.7f * std::sin(w) * a2);
          },
          m_hair, true);
    }
    addObject(f, b.object("hair"));
  }
}

}  // namespace toon::facegen
