// facegen: makes the bundled cartoon faces from parameters, deterministically.
//   facegen OUT_DIR                     writes OUT_DIR/pip.glb, olli.glb and bo.glb
//   facegen --check DIR                 exit 1 unless DIR holds what facegen makes
// The same build gives the same bytes: a test regenerates the faces and compares them with the
// committed ones in faces/models/.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "toon/base/temporary.h"
#include "toon/face/face.h"
#include "toon/face/gltf_io.h"

namespace {

using glm::vec2;
using glm::vec3;
using toon::face::Face;
using toon::face::Object;
using toon::face::ObjectKind;
constexpr float kPi = 3.14159265358979f;

// The shape and colours of one face. Lengths in metres.
struct Params {
  std::string name;
  int skin_u, skin_v;  // skin grid resolution (around, top to bottom)
  int detail;          // resolution multiplier for the small parts
  vec3 head;           // head radii x, y, z
  float jaw_taper;     // how much the lower face narrows toward the chin
  float chin_drop;     // extra length of the chin
  float cheek_puff;    // cheek bulge
  float eye_radius, eye_spacing, eye_height, eye_out;  // eye_out: how far an eyeball pokes out
  float iris_angle, pupil_angle;                       // angular radii on the eyeball (rad)
  float brow_height, brow_width, brow_arch, brow_thickness;
  vec3 nose;  // nose radii
  float nose_height;
  float mouth_height, mouth_width, lip_thickness, smile;
  vec3 ear;  // ear radii (thickness x, height y, depth z)
  float ear_height;
  vec3 skin_color, iris_color, lip_color, brow_color, hair_color;
  // Hair: a cap whose front edge is cut into `fringe_locks` pointed locks hanging
  // `fringe_depth` (rad of latitude) over the forehead, swept sideways by `fringe_sweep` (rad),
  // standing `hair_volume` (share of the head's radius) off the skull on top; `tufts` curved
  // spikes of `tuft_length` (m) on the crown.
  int fringe_locks = 0;
  float fringe_depth = 0, fringe_sweep = 0, hair_volume = 0.035f;
  int tufts = 0;
  float tuft_length = 0;
  bool hair_cap = true;  // false: the tufts alone
  // An animal's face: a muzzle bulging `muzzle` (share of the head's radius) around nose and
  // mouth, in `muzzle_color`; ears on top of the head (round, with an inner ear) instead of at
  // the sides; the nose in `nose_color`.
  float muzzle = 0;
  vec3 muzzle_color{0}, nose_color{0}, inner_ear_color{0};
  bool ears_on_top = false;
  float cheek_width = 0.35f;  // the cheek bulge's angular width, around and down (rad)
  float jaw_round = 1.0f;     // the lower head's superellipse exponent: 1 an ellipsoid, < 1 fuller
};

struct Builder {
  std::vector<vec3> p;
  std::vector<vec2> uv;
  std::vector<uint32_t> idx;
  std::vector<toon::face::Submesh> subs;
  std::vector<std::pair<size_t, size_t>> parts;  // each grid's first index and end

  // A (nu+1) × (nv+1) grid of f(u, v) over [0,1]², optionally closed in u, as one submesh.
  void grid(int nu, int nv, const std::function<vec3(float, float)>& f, int material,
            bool closed_u = false, const std::function<bool(float, float)>& keep = nullptr) {
    grid(
        nu, nv, f,
        [material](float, float) {
          return Cell{false, material, material};
        },
        closed_u, keep);
  }

  // How one cell is cut into two triangles: along the diagonal from its first corner (u, v) to
  // the opposite one, or (flip) along the other; and each triangle's material.
  struct Cell {
    bool flip;
    int first, second;
  };

  // The same, each cell cut and coloured as cell_of(its centre's u, v) says: one submesh per
  // material, vertices shared.
  void grid(int nu, int nv, const std::function<vec3(float, float)>& f,
            const std::function<Cell(float, float)>& cell_of, bool closed_u = false,
            const std::function<bool(float, float)>& keep = nullptr) {
    const auto base = static_cast<uint32_t>(p.size());
    const int cols = closed_u ? nu : nu + 1;
    for (int j = 0; j <= nv; ++j) {
      for (int i = 0; i < cols; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(nu);
        const float v = static_cast<float>(j) / static_cast<float>(nv);
        p.push_back(f(u, v));
        uv.push_back(vec2(u, v));
      }
    }
    const size_t first = idx.size();
    std::map<int, std::vector<uint32_t>> cells;  // by material
    for (int j = 0; j < nv; ++j) {
      for (int i = 0; i < nu; ++i) {
        const float uc = (static_cast<float>(i) + 0.5f) / static_cast<float>(nu);
        const float vc = (static_cast<float>(j) + 0.5f) / static_cast<float>(nv);
        if (keep && !keep(uc, vc)) continue;
        const auto at = [&](int ii, int jj) {
          return base + static_cast<uint32_t>(jj * cols + (closed_u ? ii % nu : ii));
        };
        const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        const Cell cell = cell_of(uc, vc);
        std::vector<uint32_t>& first_out = cells[cell.first];
        if (cell.flip)
          first_out.insert(first_out.end(), {a, b, d});
        else
          first_out.insert(first_out.end(), {a, b, c});
        std::vector<uint32_t>& second_out = cells[cell.second];
        if (cell.flip)
          second_out.insert(second_out.end(), {b, c, d});
        else
          second_out.insert(second_out.end(), {a, c, d});
      }
    }
    for (const auto& [material, indices] : cells) {
      toon::face::Submesh s;
      s.first_index = static_cast<uint32_t>(idx.size());
      s.material = material;
      idx.insert(idx.end(), indices.begin(), indices.end());
      s.index_count = static_cast<uint32_t>(indices.size());
      subs.push_back(s);
    }
    parts.emplace_back(first, idx.size());
  }

  // Turns every triangle of each grid to face outward (inward where `inward`): a surface's
  // orientation follows from how its grid is parametrised, so it is decided from the signed
  // volume about the object's centre instead (a closed grid's is the same about any point).
  void orient(bool inward) {
    vec3 c(0);
    for (const vec3& q : p)
      c += q;
    c /= static_cast<float>(std::max<size_t>(1, p.size()));
    for (const auto& [first, end] : parts) {
      double volume = 0;
      for (size_t t = first; t + 2 < end; t += 3) {
        const vec3 a = p[idx[t]] - c, b = p[idx[t + 1]] - c, e = p[idx[t + 2]] - c;
        volume += static_cast<double>(glm::dot(a, glm::cross(b, e)));
      }
      if ((volume < 0) != inward) {
        for (size_t t = first; t + 2 < end; t += 3)
          std::swap(idx[t + 1], idx[t + 2]);
      }
    }
  }

  Object object(const std::string& name, bool inward = false) {
    orient(inward);
    Object o;
    o.name = name;
    o.kind = toon::face::objectKindByName(name);
    o.positions = p;
    o.uvs = uv;
    o.indices = idx;
    o.submeshes = subs;
    // Smooth normals; vertices at one position (seams, poles) share theirs.
    std::vector<vec3> n(p.size(), vec3(0));
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
      const vec3 fn = glm::cross(p[idx[t + 1]] - p[idx[t]], p[idx[t + 2]] - p[idx[t]]);
      for (int k = 0; k < 3; ++k)
        n[idx[t + static_cast<size_t>(k)]] += fn;
    }
    std::map<std::tuple<int, int, int>, vec3> shared;
    auto key = [](vec3 q) {
      return std::make_tuple(static_cast<int>(std::lround(q.x * 1e6f)),
                             static_cast<int>(std::lround(q.y * 1e6f)),
                             static_cast<int>(std::lround(q.z * 1e6f)));
    };
    for (size_t i = 0; i < p.size(); ++i)
      shared[key(p[i])] += n[i];
    o.normals.resize(p.size());
    for (size_t i = 0; i < p.size(); ++i) {
      const vec3 s = shared[key(p[i])];
      const float len = glm::length(s);
      o.normals[i] = len > 1e-20f ? s / len : vec3(0, 0, 1);
    }
    return o;
  }
};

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
vec3 skinFront(const Params& q, float x, float y, float* out_th = nullptr,
               float* out_ph = nullptr) {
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

struct Made {
  Face face;
  std::vector<std::pair<std::string, vec3>> points;  // name "3.5", position
  std::vector<std::pair<std::string, int>> owners;   // name, object index
};

int addMaterial(Face& f, const std::string& name, vec3 color) {
  toon::face::Material m;
  m.name = name;
  m.base_color = glm::vec4(color, 1.0f);
  f.materials.push_back(m);
  return static_cast<int>(f.materials.size()) - 1;
}

void addObject(Face& f, Object o) {
  toon::face::Node n;
  n.name = o.name;
  n.object = static_cast<int>(f.objects.size());
  o.node = static_cast<int>(f.nodes.size());
  f.nodes.push_back(n);
  f.objects.push_back(std::move(o));
}

// The nearest vertex of an object to a point: driven feature points sit on vertices exactly.
vec3 snap(const Object& o, vec3 q) {
  vec3 best = o.positions[0];
  for (const vec3& p : o.positions) {
    if (glm::length(p - q) < glm::length(best - q)) best = p;
  }
  return best;
}

Face makeFace(const Params& q) {
  Face f;
  f.name = q.name;
  f.point_object.fill(-1);
  const int m_skin = addMaterial(f, "skin", q.skin_color);
  const int m_white = addMaterial(f, "eye white", vec3(0.96f, 0.96f, 0.94f));
  const int m_iris = addMaterial(f, "iris", q.iris_color);
  const int m_pupil = addMaterial(f, "pupil", vec3(0.02f, 0.02f, 0.03f));
  const int m_lip = addMaterial(f, "lips", q.lip_color);
  const int m_brow = addMaterial(f, "brows", q.brow_color);
  const int m_teeth = addMaterial(f, "teeth", vec3(0.97f, 0.95f, 0.88f));
  const int m_tongue = addMaterial(f, "tongue", vec3(0.85f, 0.35f, 0.38f));
  const int m_cavity = addMaterial(f, "mouth cavity", vec3(0.25f, 0.05f, 0.07f));
  const int m_hair = addMaterial(f, "hair", q.hair_color);
  const int m_lash = addMaterial(f, "lashes", vec3(0.13f, 0.08f, 0.07f));
  const bool animal = q.muzzle > 0;
  const int m_muzzle = animal ? addMaterial(f, "muzzle", q.muzzle_color) : m_skin;
  const int m_nose = animal ? addMaterial(f, "nose", q.nose_color) : m_skin;
  const int m_inner_ear = q.ears_on_top ? addMaterial(f, "inner ear", q.inner_ear_color) : m_skin;

  std::map<std::string, vec3> fp;  // feature points by name
  std::map<std::string, std::string> owner;

  // --- skin, with the mouth opening cut out -------------------------------------------------
  float mouth_th = 0, mouth_ph = 0;
  const vec3 mouth_centre = skinFront(q, 0, q.mouth_height, &mouth_th, &mouth_ph);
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
  const int skin_index = static_cast<int>(f.objects.size()) - 1;
  auto skin_fp = [&](const std::string& name, float x, float y) {
    fp[name] = snap(f.objects[static_cast<size_t>(skin_index)], skinFront(q, x, y));
    owner[name] = "skin";
  };

  // --- eyes: eyeball (white, iris, pupil), upper and lower lids --------------------------------
  const float d = q.detail;
  constexpr int kRoundSteps = 24;  // around an eyeball, and along a lid from corner to corner
  auto res = [&](float n) { return std::max(3, static_cast<int>(std::lround(n * d))); };
  for (int side = 0; side < 2; ++side) {
    const float sx = side == 0 ? 1.0f : -1.0f;
    const std::string L = side == 0 ? "L" : "R";
    const vec3 surface = skinFront(q, sx * q.eye_spacing, q.eye_height);
    const vec3 c = surface - vec3(0, 0, q.eye_radius * (1.0f - q.eye_out));
    const float r = q.eye_radius;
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
    // Lids: lunes of spheres just outside the eyeball, each between two half great circles
    // through the eye's horizontal axis (X), the margin and the far edge; the lune reaches from
    // corner to corner, the poles ±X. A lid turns about that axis (deform.cpp), so its margin
    // stays a great circle through both corners at every closure: closed, the upper and lower
    // margins lie on one circle from corner to corner, with no eye white left between them.
    // Angle a about X (0 forward, +: up), polar angle k from +X. Neutral: tangent to the iris.
    // The upper lid is a little larger, so where a blink closes it past the lower one it passes
    // outside it; its inner side lies inside the lower one's outer side, so the seam is shut.
    const float wmax = 1.25f;  // the eye corners' azimuth from the front
    auto shell = [&](float e, float w, float rad) {
      return c + rad * vec3(std::cos(e) * std::sin(w), std::sin(e), std::cos(e) * std::cos(w));
    };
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
            if (j <= rows)
              return lune(margin + (far - margin) * static_cast<float>(j) / rows, k, rl);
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
    const float rl = r * 1.05f;
    // Eye corners and outer lid points (not moved by FAPs).
    fp[side == 0 ? "3.7" : "3.12"] = shell(0, sx * wmax, rl);
    fp[side == 0 ? "3.11" : "3.8"] = shell(0, -sx * wmax, rl);
    fp[side == 0 ? "3.13" : "3.14"] = shell(1.0f, 0, rl);
    fp[side == 0 ? "3.9" : "3.10"] = shell(-1.0f, 0, rl);
    for (const char* id : {"3.7", "3.12", "3.11", "3.8", "3.13", "3.14", "3.9", "3.10"}) {
      if (fp.count(id) && !owner.count(id)) owner[id] = "skin";
    }

    // --- brow: a flattened tube along an arch above the eye ---------------------------------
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
            return pt +
                   n * (0.35f * q.brow_thickness * taper * (1 + std::cos(a)) * 0.5f + 0.0015f) +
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

    // --- ear --------------------------------------------------------------------------------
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

    // --- cheeks -----------------------------------------------------------------------------
    skin_fp(side == 0 ? "5.1" : "5.2", sx * (0.5f * q.mouth_width + 0.35f * q.head.x),
            0.5f * (q.mouth_height + q.nose_height));
    skin_fp(side == 0 ? "5.3" : "5.4", sx * (q.eye_spacing + 0.25f * q.head.x),
            q.eye_height - 1.3f * q.eye_radius);
  }

  // --- nose: a round ball on the front ------------------------------------------------------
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
    skin_fp("9.6", -0.45f * q.nose.x, q.eye_height);
    skin_fp("9.7", 0.45f * q.nose.x, q.eye_height);
    skin_fp("9.12", 0, q.eye_height - 0.26f * (q.eye_height - bottom));
    skin_fp("9.13", 0.68f * q.nose.x, q.eye_height - 0.43f * (q.eye_height - bottom));
    skin_fp("9.14", -0.68f * q.nose.x, q.eye_height - 0.43f * (q.eye_height - bottom));
  }

  // --- lips: two tubes along the mouth line, thinning to the corners -------------------------
  auto mouth_line = [&](float s) {  // s in [-1, 1], +1 the face's left corner
    const float x = s * 0.5f * q.mouth_width;
    const float y = q.mouth_height + q.smile * s * s;
    float th = 0, ph = 0;
    skinFront(q, x, y, &th, &ph);
    return std::make_pair(skinAt(q, th, ph) + skinNormal(q, th, ph) * 0.002f,
                          skinNormal(q, th, ph));
  };
  for (int upper = 1; upper >= 0; --upper) {
    const float sgn = upper ? 1.0f : -1.0f;
    Builder b;
    const int nu = 4 * res(4);  // along the mouth: a multiple of 4, so s = 0, ±0.5 are rows
    b.grid(
        res(8), nu,
        [&](float v, float u) {  // grid u: around (closed), grid v: along
          const float s = 2 * u - 1;
          auto [pt, n] = mouth_line(s);
          const float h =
              q.lip_thickness * (upper ? 0.8f : 1.0f) * std::pow(std::max(0.0f, 1 - s * s), 0.6f);
          const float a =
              v * 2 * kPi;  // around the tube; a = 0 at the mouth line's side facing out
          const vec3 up(0, sgn, 0);
          // centre above (upper) or below the line by h/2; the tube touches the line at its inner
          // edge
          return pt + up * (0.5f * h * (1 - std::cos(a))) + n * (0.45f * h * std::sin(a)) * sgn;
        },
        m_lip, true);
    const std::string name = upper ? "lip.upper" : "lip.lower";
    addObject(f, b.object(name));
    const Object& lip = f.objects.back();
    auto contour = [&](float s, bool inner) {
      auto [pt, n] = mouth_line(s);
      const float h =
          q.lip_thickness * (upper ? 0.8f : 1.0f) * std::pow(std::max(0.0f, 1 - s * s), 0.6f);
      return snap(lip, inner ? pt : pt + vec3(0, sgn * h, 0));
    };
    if (upper) {
      fp["2.2"] = contour(0, true);
      fp["2.6"] = contour(0.5f, true);
      fp["2.7"] = contour(-0.5f, true);
      fp["2.4"] = contour(1, true);
      fp["2.5"] = contour(-1, true);
      fp["8.1"] = contour(0, false);
      fp["8.5"] = contour(0.5f, false);
      fp["8.6"] = contour(-0.5f, false);
      fp["8.10"] = contour(0.25f, false);
      fp["8.9"] = contour(-0.25f, false);
      for (const char* id : {"2.2", "2.6", "2.7", "2.4", "2.5", "8.1", "8.5", "8.6", "8.9", "8.10"})
        owner[id] = name;
      // Outer corners: just beyond the inner ones, on the skin.
      fp["8.3"] = mouth_line(1.08f).first;
      fp["8.4"] = mouth_line(-1.08f).first;
      owner["8.3"] = owner["8.4"] = "skin";
    } else {
      fp["2.3"] = contour(0, true);
      fp["2.8"] = contour(0.5f, true);
      fp["2.9"] = contour(-0.5f, true);
      fp["8.2"] = contour(0, false);
      fp["8.7"] = contour(0.5f, false);
      fp["8.8"] = contour(-0.5f, false);
      for (const char* id : {"2.3", "2.8", "2.9", "8.2", "8.7", "8.8"})
        owner[id] = name;
    }
  }
  // Cupid's bow a touch higher than the outer lip's middle.
  fp["8.9"].y += 0.0008f;
  fp["8.10"].y += 0.0008f;

  // --- teeth, tongue and the mouth's inside ---------------------------------------------------
  const float mz = mouth_centre.z;
  const float mw = 0.5f * q.mouth_width;
  for (int upper = 1; upper >= 0; --upper) {
    const float sgn = upper ? 1.0f : -1.0f;
    const float top = q.mouth_height + sgn * 0.2f * q.lip_thickness;
    const float h = 0.75f * q.lip_thickness;
    Builder b;
    b.grid(
        res(6), res(14),
        [&](float v, float u) {         // grid u: around (closed), grid v: along
          const float s = 2 * u - 1;    // along the arch
          const float a = v * 2 * kPi;  // around a rounded cross-section
          const float x = s * mw * 0.85f;
          const float z = mz - 0.012f - 0.5f * mw * s * s;
          return vec3(x, top + sgn * 0.5f * h * (1 - std::cos(a)), z + 0.0025f * std::sin(a));
        },
        m_teeth, true);
    const std::string name = upper ? "teeth.upper" : "teeth.lower";
    addObject(f, b.object(name));
    const vec3 front(0, 0, mz - 0.012f + 0.0025f);
    fp[upper ? "9.8" : "9.11"] = front + vec3(0, top + sgn * h, 0) - vec3(0, 0, 0.002f);
    fp[upper ? "9.10" : "9.9"] = front + vec3(0, top, 0);
    // 9.8 top of upper teeth, 9.10 bottom of upper; 9.11 top of lower, 9.9 bottom of lower
    if (!upper) std::swap(fp["9.11"], fp["9.9"]);
    owner[upper ? "9.8" : "9.11"] = owner[upper ? "9.10" : "9.9"] = name;
  }
  {
    const vec3 c(0, q.mouth_height - 0.9f * q.lip_thickness, mz - 0.03f);
    const vec3 rad(0.75f * mw, 0.35f * q.lip_thickness, 0.028f);
    Builder b;
    b.grid(
        res(12), res(8),
        [&](float u, float v) {
          const float a = (0.5f - v) * kPi, w = u * 2 * kPi;
          const float flat = a > 0 ? 0.6f : 1.0f;
          return c + vec3(rad.x * std::cos(a) * std::sin(w), flat * rad.y * std::sin(a),
                          rad.z * std::cos(a) * std::cos(w));
        },
        m_tongue, true);
    addObject(f, b.object("tongue"));
    const Object& t = f.objects.back();
    fp["6.1"] = snap(t, c + vec3(0, 0, rad.z));
    fp["6.2"] = snap(t, c + vec3(0, 0.6f * rad.y, 0));
    fp["6.3"] = snap(t, c + vec3(rad.x, 0, 0));
    fp["6.4"] = snap(t, c + vec3(-rad.x, 0, 0));
    for (const char* id : {"6.1", "6.2", "6.3", "6.4"})
      owner[id] = "tongue";
  }
  {
    // A closed ellipsoid facing inward around teeth and tongue. Drawn with back faces culled, only
    // its far inside shows, and only through the mouth: what pokes out of the skin faces away.
    const vec3 c(0, q.mouth_height - 0.8f * q.lip_thickness, mz - 0.032f);
    const vec3 rad(1.15f * mw, 2.4f * q.lip_thickness + 0.01f, 0.042f);
    Builder b;
    b.grid(
        res(14), res(10),
        [&](float u, float v) {
          const float a = (0.5f - v) * kPi, w = u * 2 * kPi;
          vec3 pt = c + vec3(rad.x * std::cos(a) * std::sin(w), rad.y * std::sin(a),
                             rad.z * std::cos(a) * std::cos(w));
          // Its front stays a little inside the skin: where it came out (below the mouth,
          // where the chin recedes), its inside showed as a dark crease on a turned face.
          if (pt.z > c.z) pt.z = std::min(pt.z, skinFront(q, pt.x, pt.y).z - 0.003f);
          return pt;
        },
        m_cavity, true);
    addObject(f, b.object("mouth.cavity", true));
  }

  // --- hair: a cap with a fringe of pointed locks over the forehead, and tufts on the crown --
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

  // --- the rest of the skin points --------------------------------------------------------------
  skin_fp("2.10", 0, q.mouth_height - 0.55f * (q.head.y + q.chin_drop + q.mouth_height) * 0.5f);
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
  skin_fp("2.11", 0.32f * q.mouth_width, 0.5f * (chin_y + fp["2.10"].y));
  skin_fp("2.12", -0.32f * q.mouth_width, 0.5f * (chin_y + fp["2.10"].y));
  {
    const vec3 j = skinAt(q, 1.05f, -0.55f);
    fp["2.13"] = j;
    fp["2.14"] = vec3(-j.x, j.y, j.z);
    owner["2.13"] = owner["2.14"] = "skin";
  }
  skin_fp("11.1", 0, q.head.y * 0.62f);
  skin_fp("11.2", -0.45f * q.head.x, q.head.y * 0.55f);
  skin_fp("11.3", 0.45f * q.head.x, q.head.y * 0.55f);
  fp["11.4"] = skinAt(q, 0, 1.35f);
  fp["11.5"] = fp["11.4"] * 1.035f;
  fp["11.6"] = skinAt(q, kPi, 0.2f);
  owner["11.4"] = owner["11.6"] = "skin";
  owner["11.5"] = "hair";
  fp["7.1"] = vec3(0, fp["2.1"].y + 0.25f * q.head.y, -0.35f * q.head.z);  // top of the spine

  // Feature points as empty nodes under their objects.
  for (const auto& [name, pos] : fp) {
    const auto id = toon::fap::featurePointByName(name);
    if (!id) {
      std::fprintf(stderr, "facegen: bad point %s\n", name.c_str());
      std::exit(1);
    }
    const auto i = static_cast<size_t>(*toon::fap::featurePointIndex(*id));
    f.points.present.set(i);
    f.points.position[i] = {pos.x, pos.y, pos.z};
    toon::face::Node n;
    n.name = "fp." + name;
    n.feature_point = static_cast<int>(i);
    n.local = glm::mat4(1.0f);
    n.local[3] = glm::vec4(pos, 1.0f);
    const std::string o = owner.count(name) ? owner[name] : "skin";
    for (size_t k = 0; k < f.objects.size(); ++k) {
      if (f.objects[k].name == o) {
        n.parent = f.objects[k].node;
        f.point_object[i] = static_cast<int>(k);
      }
    }
    f.nodes.push_back(n);
  }
  return f;
}

Params pip() {
  Params q;
  q.name = "pip";
  q.skin_u = 104, q.skin_v = 68, q.detail = 1.6f;
  q.head = vec3(0.085f, 0.095f, 0.088f);
  q.jaw_taper = 0.18f, q.chin_drop = 0.004f, q.cheek_puff = 0.07f;
  q.eye_radius = 0.019f, q.eye_spacing = 0.026f, q.eye_height = 0.012f, q.eye_out = 0.55f;
  q.iris_angle = 0.55f, q.pupil_angle = 0.28f;
  q.brow_height = 0.042f, q.brow_width = 0.028f, q.brow_arch = 0.006f, q.brow_thickness = 0.0025f;
  q.nose = vec3(0.011f, 0.0095f, 0.012f), q.nose_height = -0.018f;
  q.mouth_height = -0.045f, q.mouth_width = 0.042f, q.lip_thickness = 0.0055f, q.smile = 0.004f;
  q.ear = vec3(0.006f, 0.02f, 0.014f), q.ear_height = 0.0f;
  q.skin_color = vec3(1.0f, 0.78f, 0.62f), q.iris_color = vec3(0.2f, 0.45f, 0.85f);
  q.lip_color = vec3(0.86f, 0.36f, 0.38f), q.brow_color = vec3(0.3f, 0.18f, 0.1f);
  q.hair_color = vec3(0.45f, 0.25f, 0.12f);
  q.cheek_width = 0.5f;  // a narrower cheek made a fold under the lips, seen turned
  q.fringe_locks = 5, q.fringe_depth = 0.32f, q.fringe_sweep = 0.18f, q.hair_volume = 0.05f;
  q.tufts = 3, q.tuft_length = 0.022f;
  return q;
}

Params olli() {
  Params q;
  q.name = "olli";
  q.skin_u = 176, q.skin_v = 124, q.detail = 2.6f;
  q.head = vec3(0.072f, 0.118f, 0.085f);
  q.jaw_taper = 0.14f, q.chin_drop = 0.012f, q.cheek_puff = 0.03f, q.jaw_round = 0.75f;
  q.eye_radius = 0.016f, q.eye_spacing = 0.024f, q.eye_height = 0.022f, q.eye_out = 0.5f;
  q.iris_angle = 0.5f, q.pupil_angle = 0.25f;
  q.brow_height = 0.05f, q.brow_width = 0.026f, q.brow_arch = 0.004f, q.brow_thickness = 0.003f;
  q.nose = vec3(0.009f, 0.016f, 0.016f), q.nose_height = -0.012f;
  q.mouth_height = -0.05f, q.mouth_width = 0.038f, q.lip_thickness = 0.005f, q.smile = 0.002f;
  q.ear = vec3(0.008f, 0.034f, 0.024f), q.ear_height = 0.05f;
  q.skin_color = vec3(0.93f, 0.72f, 0.55f), q.iris_color = vec3(0.25f, 0.6f, 0.3f);
  q.lip_color = vec3(0.8f, 0.4f, 0.4f), q.brow_color = vec3(0.8f, 0.4f, 0.1f);
  q.hair_color = vec3(0.9f, 0.45f, 0.1f);
  q.fringe_locks = 7, q.fringe_depth = 0.22f, q.fringe_sweep = -0.25f, q.hair_volume = 0.06f;
  q.tufts = 3, q.tuft_length = 0.022f;
  return q;
}

// bo: a bear cub, to show that the faces are not one template: round ears on top, a pale
// muzzle with a dark nose, bead eyes with little white, a tuft of fur on the crown.
Params bo() {
  Params q;
  q.name = "bo";
  q.skin_u = 128, q.skin_v = 84, q.detail = 1.6f;
  q.head = vec3(0.092f, 0.088f, 0.084f);
  q.jaw_taper = 0.08f, q.chin_drop = 0.0f, q.cheek_puff = 0.1f, q.cheek_width = 0.55f;
  q.jaw_round = 0.8f;
  q.muzzle = 0.16f;
  q.eye_radius = 0.014f, q.eye_spacing = 0.03f, q.eye_height = 0.016f, q.eye_out = 0.5f;
  q.iris_angle = 0.78f, q.pupil_angle = 0.42f;
  q.brow_height = 0.04f, q.brow_width = 0.02f, q.brow_arch = 0.003f, q.brow_thickness = 0.003f;
  q.nose = vec3(0.014f, 0.009f, 0.01f), q.nose_height = -0.014f;
  q.mouth_height = -0.04f, q.mouth_width = 0.034f, q.lip_thickness = 0.0045f, q.smile = 0.003f;
  q.ear = vec3(0.008f, 0.024f, 0.0f), q.ear_height = 0.95f, q.ears_on_top = true;
  q.skin_color = vec3(0.66f, 0.44f, 0.26f), q.iris_color = vec3(0.3f, 0.18f, 0.08f);
  q.lip_color = vec3(0.45f, 0.2f, 0.16f), q.brow_color = vec3(0.3f, 0.18f, 0.1f);
  q.hair_color = vec3(0.55f, 0.35f, 0.2f);
  q.muzzle_color = vec3(0.95f, 0.83f, 0.66f), q.nose_color = vec3(0.16f, 0.1f, 0.08f);
  q.inner_ear_color = vec3(0.93f, 0.7f, 0.6f);
  // no cap of hair, only a tuft of fur: a cap that never leaves the crown
  q.hair_cap = false, q.hair_volume = 0.0f, q.tufts = 3, q.tuft_length = 0.016f;
  return q;
}

}  // namespace

// facegen --check DIR: the faces in DIR are the ones this generator makes (same objects, topology
// and materials; positions and points within 1e-6 m, which absorbs libm's last-bit differences
// between machines).
int check(const std::string& dir) {
  int failed = 0;
  for (const Params& q : {pip(), olli(), bo()}) {
    const Face made = makeFace(q);
    const std::string path = dir + "/" + q.name + ".glb";
    auto file = toon::face::loadFace(path);
    if (!file) {
      std::fprintf(stderr, "%s\n", file.error().text().c_str());
      ++failed;
      continue;
    }
    const Face& f = file.value();
    std::string why;
    if (f.objects.size() != made.objects.size()) why = "object count";
    for (size_t i = 0; why.empty() && i < made.objects.size(); ++i) {
      const Object& a = made.objects[i];
      const Object& b = f.objects[i];
      if (a.name != b.name || a.indices != b.indices || a.positions.size() != b.positions.size()) {
        why = "object " + a.name;
        break;
      }
      for (size_t v = 0; v < a.positions.size(); ++v) {
        if (glm::length(a.positions[v] - b.positions[v]) > 1e-6f) why = "positions of " + a.name;
      }
    }
    for (int i = 0; why.empty() && i < toon::fap::kFeaturePointCount; ++i) {
      const auto& a = made.points.position[static_cast<size_t>(i)];
      const auto& b = f.points.position[static_cast<size_t>(i)];
      if (glm::length(vec3(a[0], a[1], a[2]) - vec3(b[0], b[1], b[2])) > 1e-6f)
        why = "feature points";
    }
    if (!why.empty()) {
      std::fprintf(stderr, "%s: differs from what facegen makes (%s); run build/bin/facegen %s\n",
                   path.c_str(), why.c_str(), dir.c_str());
      ++failed;
    }
  }
  return failed > 0 ? 1 : 0;
}

int main(int argc, char** argv) {
  // A signal while a face is saved removes the save's temporary file; the old face stays.
  toon::base::installTemporaryCleanup();
  if (argc == 3 && std::string(argv[1]) == "--check") return check(argv[2]);
  if (argc != 2) {
    std::fprintf(stderr, "usage: facegen OUT_DIR | --check DIR\n");
    return 2;
  }
  for (const Params& q : {pip(), olli(), bo()}) {
    const Face face = makeFace(q);
    size_t vertices = 0;
    for (const Object& o : face.objects)
      vertices += o.positions.size();
    const std::string path = std::string(argv[1]) + "/" + q.name + ".glb";
    if (auto saved = toon::face::saveFace(path, face); !saved) {
      std::fprintf(stderr, "%s\n", saved.error().text().c_str());
      return 1;
    }
    std::printf("%s: %zu objects, %zu vertices, %zu feature points\n", path.c_str(),
                face.objects.size(), vertices, face.points.present.count());
  }
  return 0;
}
