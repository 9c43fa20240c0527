// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/face_fit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace toon::face {
namespace {

using fap::FeaturePointId;
constexpr int kN = fap::kFeaturePointCount;

int dense(FeaturePointId id) {
  return *fap::featurePointIndex(id);
}

glm::vec3 at(const Face& f, int i) {
  const auto& p = f.points.position[static_cast<size_t>(i)];
  return {p[0], p[1], p[2]};
}

// face = s · template + o, per axis.
struct AxisMap {
  glm::vec3 s{1.0f}, o{0.0f};
  glm::vec3 operator()(const glm::vec3& t) const { return s * t + o; }
  glm::vec3 inverse(const glm::vec3& p) const { return (p - o) / s; }
};

// A face's anchor frame from its own five anchors.
AxisMap anchorFrame(const Face& f) {
  const glm::vec3 l = at(f, dense({3, 5})), r = at(f, dense({3, 6}));
  const glm::vec3 nose = at(f, dense({9, 3}));
  const glm::vec3 corners = 0.5f * (at(f, dense({8, 3})) + at(f, dense({8, 4})));
  AxisMap m;
  m.o = 0.5f * (l + r);
  m.s.x = std::max(1e-6f, l.x - r.x);
  m.s.y = std::max(0.2f * m.s.x, m.o.y - corners.y);
  m.s.z = std::max(0.2f * m.s.x, nose.z - m.o.z);
  return m;
}

// Least squares per axis of face = s · t + o over pairs; axes the pairs do not spread over take
// the mean scale of the others and keep `fallback`'s where none spreads.
AxisMap fitMap(const std::vector<std::pair<glm::vec3, glm::vec3>>& pairs, const AxisMap& fallback) {
  AxisMap m = fallback;
  if (pairs.empty()) return m;
  bool fitted[3] = {false, false, false};
  for (int k = 0; k < 3; ++k) {
    double st = 0, sf = 0;
    for (const auto& [t, f] : pairs) {
      st += static_cast<double>(t[k]);
      sf += static_cast<double>(f[k]);
    }
    const double n = static_cast<double>(pairs.size());
    const double mt = st / n, mf = sf / n;
    double stt = 0, stf = 0;
    for (const auto& [t, f] : pairs) {
      const double dt = static_cast<double>(t[k]) - mt;
      stt += dt * dt;
      stf += dt * (static_cast<double>(f[k]) - mf);
    }
    if (stt > 0.05 * n && stf / stt > 0) {
      m.s[k] = static_cast<float>(stf / stt);
      m.o[k] = static_cast<float>(mf - static_cast<double>(m.s[k]) * mt);
      fitted[k] = true;
    }
  }
  float ratio = 0;
  int n_fit = 0;
  for (int k = 0; k < 3; ++k) {
    if (fitted[k]) {
      ratio += m.s[k] / fallback.s[k];
      ++n_fit;
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (fitted[k]) continue;
    if (n_fit > 0) m.s[k] = fallback.s[k] * ratio / static_cast<float>(n_fit);
    double off = 0;
    for (const auto& [t, f] : pairs)
      off += static_cast<double>(f[k] - m.s[k] * t[k]);
    m.o[k] = static_cast<float>(off / static_cast<double>(pairs.size()));
  }
  return m;
}

struct Bounds {
  glm::vec3 lo{1e30f}, hi{-1e30f};
};
Bounds bounds(const Object& o) {
  Bounds b;
  for (const glm::vec3& p : o.positions) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
  }
  return b;
}

glm::vec3 closestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                            const glm::vec3& c) {
  // Ericson, Real-Time Collision Detection 5.1.5.
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = 1.0f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

glm::vec3 closestOnObject(const Object& o, const glm::vec3& p) {
  glm::vec3 best = p;
  float best_d = 1e30f;
  for (size_t t = 0; t + 2 < o.indices.size(); t += 3) {
    const glm::vec3 q = closestOnTriangle(
        p, o.positions[o.indices[t]], o.positions[o.indices[t + 1]], o.positions[o.indices[t + 2]]);
    const float d = glm::dot(q - p, q - p);
    if (d < best_d) {
      best_d = d;
      best = q;
    }
  }
  return best;
}

// Where the line through (x, y) along Z meets the object nearest to depth z, within `reach`.
std::optional<glm::vec3> straightAhead(const Object& o, const glm::vec3& p, float reach) {
  std::optional<glm::vec3> best;
  for (size_t t = 0; t + 2 < o.indices.size(); t += 3) {
    const glm::vec3 a = o.positions[o.indices[t]], b = o.positions[o.indices[t + 1]],
                    c = o.positions[o.indices[t + 2]];
    const glm::vec2 q(p.x, p.y), a2(a.x, a.y), b2(b.x, b.y), c2(c.x, c.y);
    const glm::vec2 e0 = b2 - a2, e1 = c2 - a2, r = q - a2;
    const float det = e0.x * e1.y - e0.y * e1.x;
    if (std::fabs(det) < 1e-14f) continue;
    const float wb = (r.x * e1.y - r.y * e1.x) / det, wc = (e0.x * r.y - e0.y * r.x) / det;
    if (wb < 0 || wc < 0 || wb + wc > 1) continue;
    const float z = a.z + wb * (b.z - a.z) + wc * (c.z - a.z);
    if (std::fabs(z - p.z) > reach) continue;
    if (!best || z > best->z) best = glm::vec3(p.x, p.y, z);
  }
  return best;
}

bool fallsBackToSkin(ObjectKind k) {
  switch (k) {
    case ObjectKind::teeth_upper:
    case ObjectKind::teeth_lower:
    case ObjectKind::tongue:
    case ObjectKind::mouth_cavity:
      return false;
    default:
      return true;
  }
}

// The foremost vertex of an object within `radius` of p across (x, y).
std::optional<glm::vec3> foremost(const Object& o, const glm::vec3& p, float radius) {
  std::optional<glm::vec3> best;
  for (const glm::vec3& v : o.positions) {
    if (glm::length(glm::vec2(v.x - p.x, v.y - p.y)) > radius) continue;
    if (!best || v.z > best->z) best = v;
  }
  return best;
}

}  // namespace

base::Result<PointTemplate> pointTemplate(std::span<const Face* const> faces) {
  PointTemplate t;
  if (faces.empty()) return base::Error{"", 0, 0, "no faces to learn the point layout from"};
  std::array<std::map<ObjectKind, int>, kN> kinds;
  std::array<int, kN> on_surface{};
  for (const Face* f : faces) {
    for (int i = 0; i < kN; ++i) {
      if (!f->points.present[static_cast<size_t>(i)]) {
        return base::Error{f->name, 0, 0,
                           "feature point " + fap::featurePointName(fap::featurePointAt(i)) +
                               " is missing: a template face needs all 84"};
      }
    }
    const AxisMap m = anchorFrame(*f);
    for (int i = 0; i < kN; ++i) {
      t.position[static_cast<size_t>(i)] += m.inverse(at(*f, i)) / static_cast<float>(faces.size());
      const int obj = f->point_object[static_cast<size_t>(i)];
      const ObjectKind k = obj >= 0 ? f->objects[static_cast<size_t>(obj)].kind : ObjectKind::skin;
      ++kinds[static_cast<size_t>(i)][k];
      if (obj >= 0) {
        const glm::vec3 q = closestOnObject(f->objects[static_cast<size_t>(obj)], at(*f, i));
        if (glm::length(q - at(*f, i)) < 0.03f * m.s.x) ++on_surface[static_cast<size_t>(i)];
      }
    }
    const std::optional<int> skin = findObject(*f, ObjectKind::skin);
    if (!skin) return base::Error{f->name, 0, 0, "no skin: a template face needs one"};
    const Bounds b = bounds(f->objects[static_cast<size_t>(*skin)]);
    t.skin_lo += m.inverse(b.lo) / static_cast<float>(faces.size());
    t.skin_hi += m.inverse(b.hi) / static_cast<float>(faces.size());
    for (int i = 0; i < kN; ++i) {
      const int obj = f->point_object[static_cast<size_t>(i)];
      const Bounds ob = obj >= 0 ? bounds(f->objects[static_cast<size_t>(obj)]) : b;
      const float n = static_cast<float>(faces.size());
      t.in_object[static_cast<size_t>(i)] +=
          (at(*f, i) - ob.lo) / glm::max(ob.hi - ob.lo, glm::vec3(1e-6f)) / n;
      t.in_skin[static_cast<size_t>(i)] +=
          (at(*f, i) - b.lo) / glm::max(b.hi - b.lo, glm::vec3(1e-6f)) / n;
    }
  }
  for (int i = 0; i < kN; ++i) {
    const auto& ks = kinds[static_cast<size_t>(i)];
    t.kind[static_cast<size_t>(i)] = std::max_element(ks.begin(), ks.end(), [](auto& a, auto& b) {
                                       return a.second < b.second;
                                     })->first;
    t.on_surface[static_cast<size_t>(i)] =
        2 * on_surface[static_cast<size_t>(i)] > static_cast<int>(faces.size());
    const glm::vec3 p = t.position[static_cast<size_t>(i)];
    const glm::vec3 m(-p.x, p.y, p.z);
    int best = i;
    float best_d = 1e30f;
    for (int j = 0; j < kN; ++j) {
      const float d = glm::length(t.position[static_cast<size_t>(j)] - m);
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    t.mirror[static_cast<size_t>(i)] = std::fabs(p.x) < 0.02f ? i : best;
  }
  return t;
}

base::Result<Face> fittedFace(const Face& face, const PointTemplate& tmpl,
                              std::span<const PointHint> hints, FitReport* report) {
  const std::optional<int> skin_i = findObject(face, ObjectKind::skin);
  if (!skin_i) return base::Error{face.name, 0, 0, "no skin: name the head's mesh node 'skin'"};
  const Object& skin = face.objects[static_cast<size_t>(*skin_i)];
  if (skin.indices.empty()) return base::Error{face.name, 0, 0, "the skin has no triangles"};
  std::array<std::optional<glm::vec3>, kN> hinted;
  for (const PointHint& h : hints) {
    const std::optional<int> i = fap::featurePointIndex(h.id);
    if (!i || !std::isfinite(h.position.x) || !std::isfinite(h.position.y) ||
        !std::isfinite(h.position.z)) {
      return base::Error{face.name, 0, 0,
                         "hint " + fap::featurePointName(h.id) + ": not a finite position"};
    }
    hinted[static_cast<size_t>(*i)] = h.position;
  }
  FitReport rep;
  rep.hints = static_cast<int>(hints.size());
  // The map: from the skin's bounds, then from the hints (or, with fewer than three, from the
  // pupils on the eyeballs and the nose tip).
  const Bounds sb = bounds(skin);
  AxisMap m;
  m.s = (sb.hi - sb.lo) / glm::max(tmpl.skin_hi - tmpl.skin_lo, glm::vec3(1e-6f));
  m.o = sb.lo - m.s * tmpl.skin_lo;
  std::vector<std::pair<glm::vec3, glm::vec3>> pairs;
  for (int i = 0; i < kN; ++i) {
    if (hinted[static_cast<size_t>(i)]) {
      pairs.push_back({tmpl.position[static_cast<size_t>(i)], *hinted[static_cast<size_t>(i)]});
    }
  }
  std::array<std::optional<glm::vec3>, kN> found;  // anchors found on the mesh
  if (pairs.size() < 3) {
    for (int side = 0; side < 2; ++side) {
      const int i = dense(side == 0 ? FeaturePointId{3, 5} : FeaturePointId{3, 6});
      const std::optional<int> eye =
          findObject(face, side == 0 ? ObjectKind::eyeball_l : ObjectKind::eyeball_r);
      if (hinted[static_cast<size_t>(i)] || !eye) continue;
      const Object& e = face.objects[static_cast<size_t>(*eye)];
      const Bounds eb = bounds(e);
      found[static_cast<size_t>(i)] =
          foremost(e, 0.5f * (eb.lo + eb.hi), 0.5f * (eb.hi.x - eb.lo.x));
      if (found[static_cast<size_t>(i)]) {
        pairs.push_back({tmpl.position[static_cast<size_t>(i)], *found[static_cast<size_t>(i)]});
        rep.anchors.push_back(fap::featurePointName(fap::featurePointAt(i)) + ": eyeball front");
      }
    }
    m = fitMap(pairs, m);
    const int nose = dense({9, 3});
    if (!hinted[static_cast<size_t>(nose)]) {
      const glm::vec3 e = m(tmpl.position[static_cast<size_t>(nose)]);
      found[static_cast<size_t>(nose)] = foremost(skin, e, 0.4f * m.s.x);
      if (const std::optional<int> n = findObject(face, ObjectKind::nose)) {
        const std::optional<glm::vec3> on_nose =
            foremost(face.objects[static_cast<size_t>(*n)], e, 0.4f * m.s.x);
        if (on_nose && (!found[static_cast<size_t>(nose)] ||
                        on_nose->z > found[static_cast<size_t>(nose)]->z)) {
          found[static_cast<size_t>(nose)] = on_nose;
        }
      }
      if (found[static_cast<size_t>(nose)]) {
        pairs.push_back(
            {tmpl.position[static_cast<size_t>(nose)], *found[static_cast<size_t>(nose)]});
        rep.anchors.push_back("9.3: foremost point near the midline");
      }
    }
  }
  m = fitMap(pairs, m);
  for (int i = 0; i < kN; ++i) {
    if (hinted[static_cast<size_t>(i)]) {
      rep.anchors.push_back(fap::featurePointName(fap::featurePointAt(i)) + ": hint");
    }
  }
  // Each point's object: its template kind where the face has one, else the skin.
  std::array<int, kN> owner{};
  for (int i = 0; i < kN; ++i) {
    const ObjectKind k = tmpl.kind[static_cast<size_t>(i)];
    const std::optional<int> o = findObject(face, k);
    owner[static_cast<size_t>(i)] = o ? *o : (fallsBackToSkin(k) ? *skin_i : -1);
    // Ear points on the head beside the ear: ear objects differ more than where they attach.
    if (fap::featurePointAt(i).group == 10) owner[static_cast<size_t>(i)] = *skin_i;
  }
  const float reach = 0.5f * m.s.x;
  auto snap = [&](int i, glm::vec3 p) {
    const int o = owner[static_cast<size_t>(i)];
    if (o < 0 || !tmpl.on_surface[static_cast<size_t>(i)]) return p;
    const Object& obj = face.objects[static_cast<size_t>(o)];
    if (tmpl.in_skin[static_cast<size_t>(i)].z > 0.6f) {
      // On the front: straight ahead, else the closest point.
      if (std::optional<glm::vec3> q = straightAhead(obj, p, reach)) return *q;
    }
    return closestOnObject(obj, p);
  };
  // Where each point starts: within its own object's bounds where the face has that object;
  // within the skin's for the points far from the anchors; else by the anchors' map.
  auto within = [](const Bounds& b, const glm::vec3& u) { return b.lo + u * (b.hi - b.lo); };
  std::array<glm::vec3, kN> p{};
  for (int i = 0; i < kN; ++i) {
    const ObjectKind k = tmpl.kind[static_cast<size_t>(i)];
    const std::optional<int> own = findObject(face, k);
    const int group = fap::featurePointAt(i).group;
    glm::vec3 e = m(tmpl.position[static_cast<size_t>(i)]);
    // The head pivot, the ears and the hairline and head by the skin's bounds: ear objects and
    // hair vary too much (a bear's ears sit on top, its ear points on the side).
    if (group == 7 || group == 10 || group == 11) {
      e = within(sb, tmpl.in_skin[static_cast<size_t>(i)]);
    } else if (own && k != ObjectKind::skin) {
      e = within(bounds(face.objects[static_cast<size_t>(*own)]),
                 tmpl.in_object[static_cast<size_t>(i)]);
    }
    p[static_cast<size_t>(i)] = snap(i, e);
  }
  for (int i = 0; i < kN; ++i) {
    if (found[static_cast<size_t>(i)]) p[static_cast<size_t>(i)] = *found[static_cast<size_t>(i)];
    if (hinted[static_cast<size_t>(i)]) p[static_cast<size_t>(i)] = *hinted[static_cast<size_t>(i)];
  }
  // The nose tip where no hint gave it: the foremost point near the estimate.
  {
    const int n = dense({9, 3});
    const int o = owner[static_cast<size_t>(n)];
    if (!hinted[static_cast<size_t>(n)] && o >= 0) {
      if (auto q = foremost(face.objects[static_cast<size_t>(o)], p[static_cast<size_t>(n)],
                            0.15f * m.s.x)) {
        p[static_cast<size_t>(n)] = *q;
      }
    }
  }
  // Symmetry about the midline x = m.o.x (the pupils' middle).
  const float x0 = m.o.x;
  auto mirrored = [&](glm::vec3 q) { return glm::vec3(2 * x0 - q.x, q.y, q.z); };
  for (int i = 0; i < kN; ++i) {
    const int j = tmpl.mirror[static_cast<size_t>(i)];
    const bool hi = hinted[static_cast<size_t>(i)].has_value();
    if (j == i) {
      if (!hi && !found[static_cast<size_t>(i)]) {
        glm::vec3 q = p[static_cast<size_t>(i)];
        q.x = x0;
        p[static_cast<size_t>(i)] = snap(i, q);
      }
      continue;
    }
    if (j < i) continue;
    const bool hj = hinted[static_cast<size_t>(j)].has_value();
    if (hi && hj) continue;
    if (hi || hj) {
      const int free = hi ? j : i, fixed = hi ? i : j;
      p[static_cast<size_t>(free)] = snap(free, mirrored(p[static_cast<size_t>(fixed)]));
      continue;
    }
    const glm::vec3 a = 0.5f * (p[static_cast<size_t>(i)] + mirrored(p[static_cast<size_t>(j)]));
    p[static_cast<size_t>(i)] = snap(i, a);
    p[static_cast<size_t>(j)] = snap(j, mirrored(a));
  }
  Face out = face;
  for (int i = 0; i < kN; ++i) {
    const glm::vec3 q = p[static_cast<size_t>(i)];
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {
      return base::Error{face.name, 0, 0, "the fit did not converge (a point is not finite)"};
    }
    out.points.position[static_cast<size_t>(i)] = {q.x, q.y, q.z};
    out.points.present.set(static_cast<size_t>(i));
    int o = owner[static_cast<size_t>(i)];
    if (o < 0) o = *skin_i;
    out.point_object[static_cast<size_t>(i)] = o;
  }
  if (report) *report = std::move(rep);
  return out;
}

}  // namespace toon::face
