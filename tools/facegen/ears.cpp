// facegen: an ear, at the side of the head or (an animal's) on top of it.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "maker.h"

#include <cmath>

namespace toon::facegen {

void Maker::addEar(int side) {
  const float sx = side == 0 ? 1.0f : -1.0f;
  const std::string L = side == 0 ? "L" : "R";
  if (q.ears_on_top) {
    // An animal's round ear on top of the head: a disc facing forward, tilted outward, with
    // a flatter inner ear in front of it.
    const float th = sx * 0.62f, ph = q.ear_height;
    const vec3 root = skinAt(q, th, ph);
    const vec3 out = skinNormal(q, th, ph);
    const vec3 centre = root + out * (0.55f * q.ear.y);
    const vec3 side_axis = glm::normalize(vec3(out.y, -out.x, 0)) * sx;  // across the ear
    const vec3 up_axis = glm::normalize(glm::cross(vec3(0, 0, 1), side_axis)) * sx;
    const vec3 face_axis = glm::normalize(glm::cross(side_axis, up_axis)) * sx;
    Builder b;
    auto disc = [&](vec3 at, vec3 radii) {
      return [&, at, radii](float u, float v) {
        const float a = (v - 0.5f) * kPi, w = u * 2 * kPi;
        return at + side_axis * (radii.x * std::cos(a) * std::cos(w)) +
               up_axis * (radii.y * std::sin(a)) +
               face_axis * (radii.z * std::cos(a) * std::sin(w));
      };
    };
    b.grid(res(14), res(10), disc(centre, vec3(q.ear.y, q.ear.y, q.ear.x)), m_skin, true);
    b.grid(res(12), res(8),
           disc(centre + face_axis * (0.55f * q.ear.x) - up_axis * (0.08f * q.ear.y),
                vec3(0.62f * q.ear.y, 0.6f * q.ear.y, 0.5f * q.ear.x)),
           m_inner_ear, true);
    const std::string name = "ear." + L;
    addObject(f, b.object(name));
    // The ear points stay on the skin where a person's ears are: the rig's triangles and its
    // cylinder (whose axis lies between 10.1 and 10.2) are laid out around them. The ears on
    // top lie outside every triangle, so they turn with the head.
    const vec3 side_root = skinAt(q, sx * 1.45f, 0.0f);
    auto set = [&](const char* left, const char* right, vec3 pt) {
      const std::string id = side == 0 ? left : right;
      fp[id] = pt;
      owner[id] = "skin";
    };
    const float h = 0.5f * q.ear.y;
    set("10.1", "10.2", side_root + vec3(0, h, -0.2f * h));
    set("10.3", "10.4", side_root + vec3(0, 0, -0.6f * h));
    set("10.5", "10.6", side_root + vec3(0, -h, 0));
    set("10.7", "10.8", side_root + vec3(0, -0.6f * h, 0.2f * h));
    set("10.9", "10.10", side_root + vec3(0, 0.6f * h, 0.2f * h));
  } else {
    const float th = sx * 1.45f;
    const vec3 root = skinAt(q, th, q.ear_height);
    const vec3 centre = root + vec3(sx * q.ear.x * 0.6f, q.ear.y * 0.15f, -q.ear.z * 0.2f);
    Builder b;
    auto ear = [&](float u, float v) {
      const float a = (v - 0.5f) * kPi, w = u * 2 * kPi;
      // a flattened, slightly tilted ellipsoid with a cupped front
      vec3 e(q.ear.x * std::cos(a) * std::cos(w), q.ear.y * std::sin(a),
             q.ear.z * std::cos(a) * std::sin(w));
      e.x *= sx;
      e.z += 0.25f * q.ear.z * std::sin(a);
      return centre + e;
    };
    b.grid(res(12), res(10), ear, m_skin, true);
    const std::string name = "ear." + L;
    addObject(f, b.object(name));
    const Object& e = f.objects.back();
    auto set = [&](const char* left, const char* right, vec3 pt, bool do_snap) {
      const std::string id = side == 0 ? left : right;
      fp[id] = do_snap ? snap(e, pt) : pt;
      owner[id] = name;
    };
    set("10.1", "10.2", centre + vec3(0, q.ear.y, 0), true);
    set("10.3", "10.4", centre + vec3(0, 0, -q.ear.z), true);
    set("10.5", "10.6", centre + vec3(0, -q.ear.y, 0.1f * q.ear.z), false);
    set("10.7", "10.8", root + vec3(0, -0.6f * q.ear.y, 0.2f * q.ear.z), false);
    set("10.9", "10.10", root + vec3(0, 0.6f * q.ear.y, 0.2f * q.ear.z), false);
  }
}

}  // namespace toon::facegen
