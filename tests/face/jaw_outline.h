// The angle of a face's lower outline at its lowest point, for the jaw tests.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "toon/face/rig.h"

namespace toon::test {

// The skin seen along -z after turning `yaw_degrees` about +y: its lower outline (the lowest
// vertex in each of 41 columns across MW0 about the lowest point) and the angle, in degrees, at
// the lowest column between the chords to the outline half an MW0 to either side. A round chin
// gives nearly 180°, a point much less.
inline float chinAngle(const face::Rig& rig, const std::vector<glm::vec3>& skin,
                       float yaw_degrees) {
  const float a = glm::radians(yaw_degrees);
  const float c = std::cos(a), s = std::sin(a);
  std::vector<glm::vec2> seen;
  seen.reserve(skin.size());
  for (const glm::vec3& p : skin)
    seen.push_back({c * p.x + s * p.z, p.y});
  // Only the lower face: under the mouth corners' height.
  const float mouth = rig.points[face::rigPointIndex({8, 3})].y;
  const glm::vec2* low = nullptr;
  for (const glm::vec2& q : seen) {
    if (q.y < mouth && (low == nullptr || q.y < low->y)) low = &q;
  }
  if (low == nullptr) return 0;
  const float half = static_cast<float>(0.5 * rig.units.mw0);
  constexpr int kColumns = 41;
  std::vector<float> bottom(kColumns, 1e9f);
  for (const glm::vec2& q : seen) {
    if (q.y >= mouth) continue;
    const float t = (q.x - (low->x - half)) / (2 * half) * (kColumns - 1);
    const int k = static_cast<int>(std::lround(t));
    if (k >= 0 && k < kColumns)
      bottom[static_cast<size_t>(k)] = std::min(bottom[static_cast<size_t>(k)], q.y);
  }
  const glm::vec2 mid(low->x, low->y);
  const glm::vec2 left(low->x - half, bottom.front()), right(low->x + half, bottom.back());
  const glm::vec2 u = glm::normalize(left - mid), v = glm::normalize(right - mid);
  return glm::degrees(std::acos(std::clamp(glm::dot(u, v), -1.0f, 1.0f)));
}

}  // namespace toon::test
