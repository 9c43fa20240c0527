// facegen: the head's skin surface, the skin object with the mouth opening cut out, and the
// feature points on the skin.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "maker.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace toon::facegen {

// The muzzle's shape, 1 at its middle, fading around; and its edge, where muzzleEdge is 0
// (negative inside), the boundary of its colour.
constexpr float kMuzzlePh = -0.33f;  // latitude of the muzzle's middle (rad)
float muzzleBump(const Params& q, float th, float ph) {
  if (q.muzzle == 0) return 0;
  return std::exp(-std::pow(th / 0.5f, 2.0f) - std::pow((ph - kMuzzlePh) / 0.38f, 2.0f));
}
float muzzleEdge(float th, float ph) {
  return std::pow(th / 0.56f, 2.0f) + std::pow((ph - kMuzzlePh - 0.04f) / 0.4f, 2.0f) - 1.0f;
}

// The head's skin surface at longitude th (0 = front, +: toward the face's left) and latitude ph.
vec3 skinAt(const Params& q, float th, float ph) {
  const float down = std::max(0.0f, -std::sin(ph));
  float rx = q.head.x * (1.0f - q.jaw_taper * down * down);
  float ry = q.head.y;
  float rz = q.head.z;
  // Cheeks: a soft bulge beside the mouth, wide enough that no fold forms under it.
  const float cheek =
      q.cheek_puff * std::exp(-std::pow((std::fabs(th) - 0.75f) / q.cheek_width, 2.0f) -
                              std::pow((ph + 0.35f) / (0.85f * q.cheek_width), 2.0f));
  rx *= 1.0f + cheek;
  rz *= 1.0f + 0.5f * cheek;
  // An animal's muzzle: a bulge forward around the nose and mouth.
  const float snout = q.muzzle * muzzleBump(q, th, ph);
  rz *= 1.0f + snout;
  rx *= 1.0f + 0.25f * snout;
  // Below the equator the head may be a superellipsoid (jaw_round < 1): a broad, round jaw.
  float cos_ph = std::cos(ph), sin_ph = std::sin(ph);
  if (ph < 0 && q.jaw_round != 1.0f) {
    cos_ph = std::pow(std::max(0.0f, cos_ph), q.jaw_round);
    sin_ph = -std::pow(-sin_ph, q.jaw_round);
  }
  vec3 s(rx * cos_ph * std::sin(th), ry * sin_ph, rz * cos_ph * std::cos(th));
  // A longer chin at the front bottom: the lower face stretched down, most at the front and all
  // the way to the bottom, so the chin stays round (a stretch that faded toward the bottom
  // pulled the middle of the jaw down past it and made a point).
  const float front = 0.5f + 0.5f * std::cos(th);
  const float down2 = down * down;
  s.y -= q.chin_drop * down * (front * front + (1 - front * front) * down2 * down2);
  return s;
}

// The skin point straight in front of (x, y): found by searching the grid parameters.
vec3 skinFront(const Params& q, float x, float y, float* out_th, float* out_ph) {
  float th = 0, ph = 0;
  for (int it = 0; it < 60; ++it) {
    const vec3 s = skinAt(q, th, ph);
    const vec3 sx = (skinAt(q, th + 1e-3f, ph) - s) / 1e-3f;
    const vec3 sy = (skinAt(q, th, ph + 1e-3f) - s) / 1e-3f;
    const float ex = x - s.x, ey = y - s.y;
    const float det = sx.x * sy.y - sx.y * sy.x;
    if (std::fabs(det) < 1e-12f) break;
    th += (ex * sy.y - ey * sy.x) / det;
    ph += (sx.x * ey - sx.y * ex) / det;
    th = std::clamp(th, -1.5f, 1.5f);
    ph = std::clamp(ph, -1.5f, 1.5f);
  }
  if (out_th) *out_th = th;
  if (out_ph) *out_ph = ph;
  return skinAt(q, th, ph);
}

vec3 skinNormal(const Params& q, float th, float ph) {
  const vec3 a = skinAt(q, th + 1e-3f, ph) - skinAt(q, th - 1e-3f, ph);
  const vec3 b = skinAt(q, th, ph + 1e-3f) - skinAt(q, th, ph - 1e-3f);
  return glm::normalize(glm::cross(a, b));
}

void Maker::addSkin() {
  float mouth_th = 0, mouth_ph = 0;
  mouth_centre = skinFront(q, 0, q.mouth_height, &mouth_th, &mouth_ph);
  float corner_th = 0, corner_ph = 0;
  skinFront(q, 0.5f * q.mouth_width, q.mouth_height, &corner_th, &corner_ph);
  const float hole_half_height = 0.35f * q.lip_thickness / q.head.y;
  {
    Builder b;
    // The grid's parameters of (u, v); where a muzzle is coloured, vertices within half a cell
    // of its edge move onto it, so the colour's border is a smooth curve, not a staircase.
    const float cell_th = 2 * kPi / static_cast<float>(q.skin_u);
    const float cell_ph = kPi / static_cast<float>(q.skin_v);
    auto angles = [&](float u, float v) {
      float th = (u - 0.5f) * 2 * kPi, ph = (0.5f - v) * kPi;
      if (!animal) return std::make_pair(th, ph);
      auto gradient = [&](float t, float p) {  // in cell units
        const float g = muzzleEdge(t, p);
        return vec3(g, (muzzleEdge(t + 1e-3f, p) - g) / 1e-3f * cell_th,
                    (muzzleEdge(t, p + 1e-3f) - g) / 1e-3f * cell_ph);
      };
      const vec3 g0 = gradient(th, ph);
      const float len0 = std::sqrt(g0.y * g0.y + g0.z * g0.z);
      if (len0 <= 0 || std::fabs(g0.x / len0) >= 0.5f) return std::make_pair(th, ph);
      for (int it = 0; it < 4; ++it) {
        const vec3 g = gradient(th, ph);
        const float len2 = g.y * g.y + g.z * g.z;
        th -= g.x * g.y / len2 * cell_th;
        ph -= g.x * g.z / len2 * cell_ph;
      }
      return std::make_pair(th, ph);
    };
    auto at = [&](float u, float v) {
      const auto [th, ph] = angles(u, v);
      return skinAt(q, th, ph);
    };
    // A cell is cut along the diagonal nearer the muzzle's edge, and a triangle is the
    // muzzle's where the mean of its corners' edge function is negative.
    auto cell_of = [&](float uc, float vc) {
      if (!animal) return Builder::Cell{false, m_skin, m_skin};
      const float hu = 0.5f / static_cast<float>(q.skin_u),
                  hv = 0.5f / static_cast<float>(q.skin_v);
      // The edge function at the grid's own corners, before they move onto the edge: there it is
      // near 0 and its sign would turn on the last bit (builds at -O1 and -O3 cut bo differently).
      auto g = [&](float du, float dv) {
        const float u = uc + du, v = vc + dv;
        return muzzleEdge((u - 0.5f) * 2 * kPi, (0.5f - v) * kPi);
      };
      // corners a (u, v), b (u + 1, v), c (u + 1, v + 1), d (u, v + 1), as the grid names them
      const float ga = g(-hu, -hv), gb = g(hu, -hv), gc = g(hu, hv), gd = g(-hu, hv);
      auto in = [&](float sum) { return sum < 0 ? m_muzzle : m_skin; };
      if (std::fabs(gb) + std::fabs(gd) < std::fabs(ga) + std::fabs(gc))
        return Builder::Cell{true, in(ga + gb + gd), in(gb + gc + gd)};
      return Builder::Cell{false, in(ga + gb + gc), in(ga + gc + gd)};
    };
    b.grid(q.skin_u, q.skin_v, at, cell_of, true, [&](float u, float v) {
      const float th = (u - 0.5f) * 2 * kPi, ph = (0.5f - v) * kPi;
      const float e = std::pow(th / (corner_th * 0.86f), 2.0f) +
                      std::pow((ph - mouth_ph) / hole_half_height, 2.0f);
      return e > 1.0f;
    });
    addObject(f, b.object("skin"));
  }
  skin_index = static_cast<int>(f.objects.size()) - 1;
}

void Maker::skinPoint(const std::string& name, float x, float y) {
  fp[name] = snap(f.objects[static_cast<size_t>(skin_index)], skinFront(q, x, y));
  owner[name] = "skin";
}

void Maker::addCheekPoints(int side) {
  const float sx = side == 0 ? 1.0f : -1.0f;
  skinPoint(side == 0 ? "5.1" : "5.2", sx * (0.5f * q.mouth_width + 0.35f * q.head.x),
            0.5f * (q.mouth_height + q.nose_height));
  skinPoint(side == 0 ? "5.3" : "5.4", sx * (q.eye_spacing + 0.25f * q.head.x),
            q.eye_height - 1.3f * q.eye_radius);
}

void Maker::addSkinPoints() {
  skinPoint("2.10", 0, q.mouth_height - 0.55f * (q.head.y + q.chin_drop + q.mouth_height) * 0.5f);
  {
    // 2.1: the bottom of the chin, the lowest front point of the skin.
    vec3 best(0, 1e9f, 0);
    for (const vec3& p : f.objects[static_cast<size_t>(skin_index)].positions) {
      if (std::fabs(p.x) < 1e-4f && p.z > 0 && p.y < best.y) best = p;
    }
    const vec3 lift = skinFront(q, 0, best.y + 0.12f * q.head.y);
    fp["2.1"] = snap(f.objects[static_cast<size_t>(skin_index)], lift);
    owner["2.1"] = "skin";
  }
  const float chin_y = fp["2.1"].y;
  skinPoint("2.11", 0.32f * q.mouth_width, 0.5f * (chin_y + fp["2.10"].y));
  skinPoint("2.12", -0.32f * q.mouth_width, 0.5f * (chin_y + fp["2.10"].y));
  {
    const vec3 j = skinAt(q, 1.05f, -0.55f);
    fp["2.13"] = j;
    fp["2.14"] = vec3(-j.x, j.y, j.z);
    owner["2.13"] = owner["2.14"] = "skin";
  }
  skinPoint("11.1", 0, q.head.y * 0.62f);
  skinPoint("11.2", -0.45f * q.head.x, q.head.y * 0.55f);
  skinPoint("11.3", 0.45f * q.head.x, q.head.y * 0.55f);
  fp["11.4"] = skinAt(q, 0, 1.35f);
  fp["11.5"] = fp["11.4"] * 1.035f;
  fp["11.6"] = skinAt(q, kPi, 0.2f);
  owner["11.4"] = owner["11.6"] = "skin";
  owner["11.5"] = "hair";
  fp["7.1"] = vec3(0, fp["2.1"].y + 0.25f * q.head.y, -0.35f * q.head.z);  // top of the spine
}

}  // namespace toon::facegen
