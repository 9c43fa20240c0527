// facegen: the nose, a round ball on the front, and the points of its bridge.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "maker.h"

#include <cmath>

namespace toon::facegen {

void Maker::addNose() {
  {
    const vec3 base = skinFront(q, 0, q.nose_height);
    const vec3 c = base + vec3(0, 0, q.nose.z * 0.35f);
    Builder b;
    b.grid(
        res(12), res(10),
        [&](float u, float v) {
          const float a = (0.5f - v) * kPi, w = u * 2 * kPi;
          return c + vec3(q.nose.x * std::cos(a) * std::sin(w), q.nose.y * std::sin(a),
                          q.nose.z * std::cos(a) * std::cos(w));
        },
        m_nose, true);
    addObject(f, b.object("nose"));
    const Object& n = f.objects.back();
    fp["9.3"] = snap(n, c + vec3(0, 0, q.nose.z));
    fp["9.1"] = snap(n, c + vec3(q.nose.x, -0.2f * q.nose.y, 0.2f * q.nose.z));
    fp["9.2"] = snap(n, c + vec3(-q.nose.x, -0.2f * q.nose.y, 0.2f * q.nose.z));
    fp["9.15"] = snap(n, c + vec3(0, -q.nose.y, 0.15f * q.nose.z));
    fp["9.4"] = c + vec3(-0.6f * q.nose.x, -0.85f * q.nose.y, 0.3f * q.nose.z);
    fp["9.5"] = c + vec3(0.6f * q.nose.x, -0.85f * q.nose.y, 0.3f * q.nose.z);
    for (const char* id : {"9.3", "9.1", "9.2", "9.15", "9.12", "9.4", "9.5"})
      owner[id] = "nose";
    // The bridge: 9.6/9.7 beside it at eye height, 9.12 a quarter of the way down to the nose's
    // bottom, 9.13/9.14 beside it lower down.
    const float bottom = fp["9.15"].y;
    skinPoint("9.6", -0.45f * q.nose.x, q.eye_height);
    skinPoint("9.7", 0.45f * q.nose.x, q.eye_height);
    skinPoint("9.12", 0, q.eye_height - 0.26f * (q.eye_height - bottom));
    skinPoint("9.13", 0.68f * q.nose.x, q.eye_height - 0.43f * (q.eye_height - bottom));
    skinPoint("9.14", -0.68f * q.nose.x, q.eye_height - 0.43f * (q.eye_height - bottom));
  }
}

}  // namespace toon::facegen
