// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/face_prepare.h"

#include "toon/face/gltf_io.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace toon::face {
namespace {

using fap::FeaturePointId;

glm::vec3 point(const Face& face, FeaturePointId id) {
  return pointPosition(face, id);
}

// The objects whose edges may fuse the lips: a mouth object (both lips in one), and the skin
// where the face has no separate lip objects (skin behind lip objects stays hidden behind them).
bool cutKind(const Face& face, ObjectKind k) {
  if (k == ObjectKind::mouth) return true;
  return k == ObjectKind::skin &&
         !(findObject(face, ObjectKind::lip_upper) && findObject(face, ObjectKind::lip_lower));
}

// The mouth's span in the projection: between the lip corners 8.3 and 8.4.
struct MouthSpan {
  float lo = 0, hi = 0;
  bool contains(float x) const { return x > lo && x < hi; }
};

MouthSpan mouthSpan(const Rig& rig) {
  const float a = rig.projection(rig.points[rigPointIndex({8, 3})]).x;
  const float b = rig.projection(rig.points[rigPointIndex({8, 4})]).x;
  return {std::min(a, b), std::max(a, b)};
}

// The mouth line's height at x of the projection (x within the line's span).
float lineHeight(const Rig& rig, float x) {
  const std::vector<glm::vec2>& line = rig.mouth_line;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    if (x <= line[i + 1].x) {
      const float t = line[i + 1].x > line[i].x ? (x - line[i].x) / (line[i + 1].x - line[i].x) : 0;
      return line[i].y + t * (line[i + 1].y - line[i].y);
    }
  }
  return line.empty() ? 0.0f : line.back().y;
}

bool below(const Rig& rig, const glm::vec3& p) {
  return belowMouthLine(rig, rig.projection(p));
}

// Where edge a→b crosses the mouth line (a and b on different sides): bisection on the side.
float crossing(const Rig& rig, const glm::vec3& a, const glm::vec3& b) {
  const bool side_a = below(rig, a);
  float t0 = 0, t1 = 1;
  for (int i = 0; i < 24; ++i) {
    const float t = 0.5f * (t0 + t1);
    (below(rig, a + t * (b - a)) == side_a ? t0 : t1) = t;
  }
  return 0.5f * (t0 + t1);
}

struct EdgeKey {
  uint32_t a, b;
  bool operator<(const EdgeKey& o) const { return a != o.a ? a < o.a : b < o.b; }
};
EdgeKey key(uint32_t a, uint32_t b) {
  return {std::min(a, b), std::max(a, b)};
}

// A cut edge: its two new vertices, the one above the line and the one below.
struct Cut {
  uint32_t upper = 0, lower = 0;
};

// The edges of one object that cross the mouth line inside the mouth's span.
std::map<EdgeKey, float> lipEdges(const Object& o, const Rig& rig, const MouthSpan& span,
                                  const std::vector<uint8_t>& side) {
  std::map<EdgeKey, float> out;
  // A side change away from the line is the projection's seam (under the chin, at the back), not
  // a crossing.
  const float tolerance = 0.05f * static_cast<float>(rig.units.es0);
  for (size_t t = 0; t + 2 < o.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      uint32_t a = o.indices[t + static_cast<size_t>(k)];
      uint32_t b = o.indices[t + static_cast<size_t>((k + 1) % 3)];
      if (side[a] == side[b]) continue;
      if (a > b) std::swap(a, b);
      if (out.count({a, b})) continue;
      const float s = crossing(rig, o.positions[a], o.positions[b]);
      const glm::vec3 p = o.positions[a] + s * (o.positions[b] - o.positions[a]);
      const glm::vec2 q = rig.projection(p);
      if (span.contains(q.x) && std::fabs(q.y - lineHeight(rig, q.x)) < tolerance) out[{a, b}] = s;
    }
  }
  return out;
}

std::vector<uint8_t> sides(const Object& o, const Rig& rig) {
  std::vector<uint8_t> side(o.positions.size());
  for (size_t v = 0; v < side.size(); ++v)
    side[v] = below(rig, o.positions[v]) ? 1 : 0;
  return side;
}

// Cuts one object along its lip edges; returns the number of edges cut.
size_t cutObject(Object& o, const Rig& rig, const MouthSpan& span, float gap) {
  const std::vector<uint8_t> side = sides(o, rig);
  const std::map<EdgeKey, float> edges = lipEdges(o, rig, span, side);
  if (edges.empty()) return 0;
  std::map<EdgeKey, Cut> cut;
  const bool has_uv = o.uvs.size() == o.positions.size();
  for (const auto& [e, s] : edges) {
    const glm::vec3 p = o.positions[e.a] + s * (o.positions[e.b] - o.positions[e.a]);
    glm::vec3 n = o.normals[e.a] + s * (o.normals[e.b] - o.normals[e.a]);
    n = glm::length(n) > 0 ? glm::normalize(n) : glm::vec3(0, 0, 1);
    Cut c;
    for (int copy = 0; copy < 2; ++copy) {
      const float dy = copy == 0 ? gap : -gap;
      (copy == 0 ? c.upper : c.lower) = static_cast<uint32_t>(o.positions.size());
      o.positions.push_back(p + glm::vec3(0, dy, 0));
      o.normals.push_back(n);
      if (has_uv) o.uvs.push_back(o.uvs[e.a] + s * (o.uvs[e.b] - o.uvs[e.a]));
    }
    cut[e] = c;
  }
  auto copyOn = [&](uint32_t a, uint32_t b, uint8_t on_side) {
    const Cut& c = cut.at(key(a, b));
    return on_side ? c.lower : c.upper;
  };
  std::vector<uint32_t> indices;
  std::vector<Submesh> submeshes;
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c) { indices.insert(indices.end(), {a, b, c}); };
  auto cutTriangle = [&](uint32_t v0, uint32_t v1, uint32_t v2) {
    const uint32_t v[3] = {v0, v1, v2};
    int n_cut = 0;
    bool is_cut[3];
    for (int k = 0; k < 3; ++k) {
      is_cut[k] = cut.count(key(v[k], v[(k + 1) % 3])) > 0;
      n_cut += is_cut[k] ? 1 : 0;
    }
    if (n_cut == 0) return emit(v0, v1, v2);
    if (n_cut == 1) {
      // The cut ends in this triangle: split the cut edge a→b towards the third corner c.
      int k = 0;
      while (!is_cut[k])
        ++k;
      const uint32_t a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
      emit(a, copyOn(a, b, side[a]), c);
      emit(copyOn(a, b, side[b]), b, c);
      return;
    }
    // Two cut edges: the lone corner a on one side, b and c on the other.
    int k = 0;
    while (!(is_cut[k] && is_cut[(k + 2) % 3]))
      ++k;
    const uint32_t a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
    emit(a, copyOn(a, b, side[a]), copyOn(a, c, side[a]));
    const uint32_t p = copyOn(a, b, side[b]), q = copyOn(a, c, side[b]);
    emit(p, b, c);
    emit(p, c, q);
  };
  std::vector<Submesh> ranges = o.submeshes;
  if (ranges.empty()) ranges.push_back({0, static_cast<uint32_t>(o.indices.size()), -1});
  for (const Submesh& s : ranges) {
    Submesh out{static_cast<uint32_t>(indices.size()), 0, s.material};
    for (uint32_t i = s.first_index; i + 2 < s.first_index + s.index_count; i += 3)
      cutTriangle(o.indices[i], o.indices[i + 1], o.indices[i + 2]);
    out.index_count = static_cast<uint32_t>(indices.size()) - out.first_index;
    submeshes.push_back(out);
  }
  o.indices = std::move(indices);
  if (!o.submeshes.empty()) o.submeshes = std::move(submeshes);
  o.morphs.clear();
  return edges.size();
}

int addMaterial(Face& f, const std::string& name, glm::vec3 rgb) {
  f.materials.push_back(Material{name, glm::vec4(rgb, 1.0f), -1});
  return static_cast<int>(f.materials.size()) - 1;
}

void addObject(Face& f, Object o) {
  Node n;
  n.name = o.name;
  n.object = static_cast<int>(f.objects.size());
  o.node = static_cast<int>(f.nodes.size());
  if (o.submeshes.size() <= 1) {
    o.submeshes = {{0, static_cast<uint32_t>(o.indices.size()),
                    o.submeshes.empty() ? -1 : o.submeshes[0].material}};
  }
  f.nodes.push_back(n);
  f.objects.push_back(std::move(o));
}

// A closed ellipsoid facing inward: the mouth cavity.
Object cavity(const Face& face, const fap::FapUnits& u, int material) {
  const float mw = static_cast<float>(u.mw0), mns = static_cast<float>(u.mns0);
  const glm::vec3 mid = 0.5f * (point(face, {8, 1}) + point(face, {8, 2}));
  glm::vec3 r(0.65f * mw, std::max(0.9f * mns, 0.45f * mw), 0.45f * mw);
  glm::vec3 c = mid + glm::vec3(0, -0.15f * r.y, -0.55f * mw);  // its front behind the lips
  // Keep its bottom above the chin (its far side would show below a chin it passed).
  if (hasPoint(face, {2, 1})) {
    const float floor = point(face, {2, 1}).y + 0.4f * (mid.y - point(face, {2, 1}).y);
    if (c.y - r.y < floor) {
      const float top = c.y + r.y;
      r.y = 0.5f * (top - floor);
      c.y = 0.5f * (top + floor);
    }
  }
  Object o;
  o.name = "mouth.cavity";
  o.kind = ObjectKind::mouth_cavity;
  constexpr int kRows = 16, kCols = 32;
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i <= kRows; ++i) {
    const float phi = -0.5f * pi + pi * static_cast<float>(i) / kRows;
    for (int j = 0; j < kCols; ++j) {
      const float th = 2 * pi * static_cast<float>(j) / kCols;
      const glm::vec3 d(std::cos(phi) * std::sin(th), std::sin(phi), std::cos(phi) * std::cos(th));
      o.positions.push_back(c + r * d);
      o.normals.push_back(-glm::normalize(d / (r * r)));
    }
  }
  for (uint32_t i = 0; i < kRows; ++i) {
    for (uint32_t j = 0; j < kCols; ++j) {
      const uint32_t a = i * kCols + j, b = i * kCols + (j + 1) % kCols;
      o.indices.insert(o.indices.end(), {a, a + kCols, b + kCols, a, b + kCols, b});
    }
  }
  o.submeshes = {{0, 0, material}};
  return o;
}

// A lid made of the skin itself: the skin's triangles over the eye between the lid's margin (the
// great circle through the face's X axis at the eye's centre and the lid point, 3.1–3.4) and a
// band beyond it, copied with their materials a hair outside the skin and outside the eye's
// opening. Open, it lies on the skin it was copied from and is not seen; closing, it turns about
// the eye's centre over the opening, as a lid of skin does.
struct EyeFrame {
  glm::vec3 centre{0.0f};
  float half_width = 0;                // the eye's half width across X (corner to corner)
  float psi_upper = 0, psi_lower = 0;  // the margins' angles about X (from +Z toward +Y)
  float psi_brow = 0;                  // the brow's middle (4.3, 4.4)
};

float psiOf(const EyeFrame& e, const glm::vec3& p) {
  const glm::vec3 q = p - e.centre;
  return std::atan2(q.y, q.z);
}

Object skinLid(const Object& skin, const EyeFrame& e, bool upper, ObjectKind kind, float gap) {
  const float opening = e.psi_upper - e.psi_lower;
  // The upper band is as tall as the opening and a little more (closed, it covers it all), and
  // stops short of the brow; only the skin's own material is copied, not what is painted on it.
  const float lo = upper ? e.psi_upper : e.psi_lower - 0.7f * opening;
  const float hi = upper ? std::min(e.psi_upper + 1.15f * opening,
                                    e.psi_upper + 0.8f * (e.psi_brow - e.psi_upper))
                         : e.psi_lower;
  int main_material = -1;
  uint32_t most = 0;
  for (const Submesh& s : skin.submeshes) {
    if (s.index_count > most) {
      most = s.index_count;
      main_material = s.material;
    }
  }
  auto across = [&](const glm::vec3& p) {
    return std::fabs(p.x - e.centre.x) <= 1.2f * e.half_width && p.z > e.centre.z;
  };
  // How far from the centre the opening's skin reaches: the lid stays outside it.
  float reach = 0;
  for (const glm::vec3& p : skin.positions) {
    const float psi = psiOf(e, p);
    if (across(p) && psi > e.psi_lower && psi < e.psi_upper) {
      reach = std::max(reach, glm::length(p - e.centre));
    }
  }
  Object o;
  o.kind = kind;
  o.name = std::string(objectKindName(kind));
  std::vector<int64_t> copy(skin.positions.size(), -1);
  std::vector<Submesh> ranges = skin.submeshes;
  if (ranges.empty()) ranges.push_back({0, static_cast<uint32_t>(skin.indices.size()), -1});
  for (const Submesh& s : ranges) {
    if (s.material != main_material && skin.submeshes.size() > 1) continue;
    Submesh out{static_cast<uint32_t>(o.indices.size()), 0, s.material};
    for (uint32_t t = s.first_index; t + 2 < s.first_index + s.index_count; t += 3) {
      const glm::vec3 g = (skin.positions[skin.indices[t]] + skin.positions[skin.indices[t + 1]] +
                           skin.positions[skin.indices[t + 2]]) /
                          3.0f;
      const float psi = psiOf(e, g);
      if (!across(g) || psi < lo || psi > hi) continue;
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t v = skin.indices[t + k];
        if (copy[v] < 0) {
          copy[v] = static_cast<int64_t>(o.positions.size());
          const glm::vec3 d = skin.positions[v] - e.centre;
          const float r = glm::length(d);
          const float r_out = std::max(r + gap, reach + 2 * gap);
          o.positions.push_back(r > 0 ? e.centre + d * (r_out / r) : skin.positions[v]);
          o.normals.push_back(skin.normals[v]);
          if (skin.uvs.size() == skin.positions.size()) o.uvs.push_back(skin.uvs[v]);
        }
        o.indices.push_back(static_cast<uint32_t>(copy[v]));
      }
    }
    out.index_count = static_cast<uint32_t>(o.indices.size()) - out.first_index;
    if (out.index_count > 0) o.submeshes.push_back(out);
  }
  return o;
}

// A row of teeth: a strip curved like a dental arch, facing forward, between heights top and
// bottom, its middle at depth z.
Object teethRow(bool upper, float top, float bottom, float z, float half_width, int material) {
  Object o;
  o.kind = upper ? ObjectKind::teeth_upper : ObjectKind::teeth_lower;
  o.name = std::string(objectKindName(o.kind));
  constexpr int kAlong = 24;
  for (int i = 0; i <= kAlong; ++i) {
    const float s = -1.0f + 2.0f * static_cast<float>(i) / kAlong;
    const float x = s * half_width, dz = -0.9f * half_width * s * s;
    const glm::vec3 n = glm::normalize(glm::vec3(1.8f * s, 0.0f, 1.0f));
    for (float y : {bottom, top}) {
      o.positions.push_back({x, y, z + dz});
      o.normals.push_back(n);
    }
  }
  for (uint32_t i = 0; i < kAlong; ++i) {
    const uint32_t a = 2 * i, b = a + 2, c = a + 3, d = a + 1;  // bottom-left, bottom-right, …
    o.indices.insert(o.indices.end(), {a, b, c, a, c, d});
  }
  o.submeshes = {{0, 0, material}};
  return o;
}

}  // namespace

size_t fusedLipEdges(const Face& face, const Rig& rig) {
  const MouthSpan span = mouthSpan(rig);
  size_t n = 0;
  for (const Object& o : face.objects) {
    if (cutKind(face, o.kind)) n += lipEdges(o, rig, span, sides(o, rig)).size();
  }
  return n;
}

void eyeSphereWithoutEyeball(const Face& face, const fap::FapUnits& units, int side,
                             glm::vec3& centre, float& radius) {
  const glm::vec3 pupil = point(face, side == 0 ? FeaturePointId{3, 5} : FeaturePointId{3, 6});
  const FeaturePointId outer = side == 0 ? FeaturePointId{3, 7} : FeaturePointId{3, 8};
  const FeaturePointId inner = side == 0 ? FeaturePointId{3, 11} : FeaturePointId{3, 12};
  radius = 0.5f * static_cast<float>(units.irisd0);
  if (hasPoint(face, outer) && hasPoint(face, inner)) {
    const glm::vec3 a = point(face, outer), b = point(face, inner);
    const float w = 0.5f * std::fabs(a.x - b.x);
    const float d = pupil.z - 0.5f * (a.z + b.z);  // how far the corners lie behind the pupil
    if (w > 0) {
      // The circle through the pupil and the corners, kept between a half and a third of a turn.
      const float r = d > 0 ? (w * w + d * d) / (2 * d) : 3 * w;
      radius = std::clamp(r, 1.02f * w, 3.0f * w);
    }
  }
  centre = pupil - glm::vec3(0, 0, radius);
}

base::Result<Face> preparedFace(const Face& face, const PrepareOptions& options,
                                PrepareReport* report) {
  base::Result<Rig> rig = buildRig(face);
  if (!rig) return rig.error();
  PrepareReport r;
  Face out = face;
  const fap::FapUnits& u = rig.value().units;
  if (options.cut_lips) {
    const MouthSpan span = mouthSpan(rig.value());
    const float gap = 1e-3f * static_cast<float>(u.es0);
    for (Object& o : out.objects) {
      if (!cutKind(face, o.kind)) continue;
      const size_t n = cutObject(o, rig.value(), span, gap);
      r.cut_edges += n;
      r.cut_vertices += 2 * n;
    }
    if (r.cut_edges > 0) {
      r.notes.push_back("cut the lip line: " + std::to_string(r.cut_edges) +
                        " edges joined the lips between 8.3 and 8.4, each now two vertices");
    }
  }
  if (options.add_cavity && !findObject(out, ObjectKind::mouth_cavity)) {
    const int m = addMaterial(out, "mouth cavity", {0.22f, 0.05f, 0.06f});
    addObject(out, cavity(out, u, m));
    r.added_cavity = true;
    r.notes.push_back("added a mouth cavity (mouth.cavity) behind the lips");
  }
  const bool has_lid =
      findObject(out, ObjectKind::lid_upper_l) || findObject(out, ObjectKind::lid_upper_r) ||
      findObject(out, ObjectKind::lid_lower_l) || findObject(out, ObjectKind::lid_lower_r);
  const std::optional<int> skin = findObject(out, ObjectKind::skin);
  if (options.add_lids && !has_lid && skin) {
    for (int side = 0; side < 2; ++side) {
      EyeFrame e;
      float radius = 0;
      if (findObject(out, side == 0 ? ObjectKind::eyeball_l : ObjectKind::eyeball_r)) {
        e.centre = rig.value().eyes[static_cast<size_t>(side)].centre;
        radius = rig.value().eyes[static_cast<size_t>(side)].radius;
      } else {
        eyeSphereWithoutEyeball(out, u, side, e.centre, radius);
      }
      const FeaturePointId outer = side == 0 ? FeaturePointId{3, 7} : FeaturePointId{3, 8};
      const FeaturePointId inner = side == 0 ? FeaturePointId{3, 11} : FeaturePointId{3, 12};
      e.half_width = hasPoint(out, outer) && hasPoint(out, inner)
                         ? 0.5f * std::fabs(point(out, outer).x - point(out, inner).x)
                         : radius;
      e.psi_upper = psiOf(e, point(out, side == 0 ? FeaturePointId{3, 1} : FeaturePointId{3, 2}));
      e.psi_lower = psiOf(e, point(out, side == 0 ? FeaturePointId{3, 3} : FeaturePointId{3, 4}));
      const FeaturePointId brow = side == 0 ? FeaturePointId{4, 3} : FeaturePointId{4, 4};
      e.psi_brow = hasPoint(out, brow) ? psiOf(e, point(out, brow))
                                       : e.psi_upper + 2 * (e.psi_upper - e.psi_lower);
      if (!(e.psi_upper > e.psi_lower) || !(e.psi_brow > e.psi_upper)) continue;
      for (bool upper : {true, false}) {
        const ObjectKind kind =
            upper ? (side == 0 ? ObjectKind::lid_upper_l : ObjectKind::lid_upper_r)
                  : (side == 0 ? ObjectKind::lid_lower_l : ObjectKind::lid_lower_r);
        Object lid = skinLid(out.objects[static_cast<size_t>(*skin)], e, upper, kind,
                             4e-3f * static_cast<float>(u.es0));
        if (lid.indices.empty()) continue;
        addObject(out, std::move(lid));
        ++r.added_lids;
      }
    }
    if (r.added_lids > 0) {
      r.notes.push_back("added " + std::to_string(r.added_lids) +
                        " lids made of the skin over the eyes (lid.upper.L … lid.lower.R)");
    }
  }
  const bool has_teeth =
      findObject(out, ObjectKind::teeth_upper) || findObject(out, ObjectKind::teeth_lower);
  const bool teeth_points = hasPoint(out, {9, 8}) && hasPoint(out, {9, 9}) &&
                            hasPoint(out, {9, 10}) && hasPoint(out, {9, 11});
  if (options.add_teeth && !has_teeth && teeth_points) {
    const int m = addMaterial(out, "teeth", {0.93f, 0.91f, 0.85f});
    const float half = 0.375f * static_cast<float>(u.mw0);  // 0.75 MW0 wide
    const glm::vec3 p8 = point(out, {9, 8}), p9 = point(out, {9, 9}), p10 = point(out, {9, 10}),
                    p11 = point(out, {9, 11});
    addObject(out, teethRow(true, std::max(p8.y, p10.y), std::min(p8.y, p10.y),
                            std::max(p8.z, p10.z), half, m));
    addObject(out, teethRow(false, std::max(p9.y, p11.y), std::min(p9.y, p11.y),
                            std::max(p9.z, p11.z), half, m));
    r.added_teeth = true;
    r.notes.push_back("added upper and lower teeth (teeth.upper, teeth.lower) between 9.8-9.11");
  } else if (options.add_teeth && !has_teeth) {
    r.notes.push_back("no teeth added: the face lacks the teeth points 9.8-9.11");
  }
  for (const Object& o : out.objects) {
    if (o.positions.size() > kMaxObjectVertices || o.indices.size() > kMaxObjectIndices) {
      return base::Error{face.name, 0, 0,
                         "object '" + o.name + "' would have " +
                             std::to_string(o.positions.size()) +
                             " vertices once prepared; a face is read with at most " +
                             std::to_string(kMaxObjectVertices) + " per object"};
    }
  }
  if (base::Result<Rig> again = buildRig(out); !again) return again.error();
  if (report) *report = std::move(r);
  return out;
}

}  // namespace toon::face
