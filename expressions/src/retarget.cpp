// SPDX-License-Identifier: GPL-3.0-or-later
// GCC 12 at -march=native reports -Warray-bounds inside its AVX-512 intrinsics when Eigen's
// Umeyama inlines (the same family of false alarms as GCC bug 105593; cmake/toon.cmake).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif
#include "toon/expr/retarget.h"

#include <nanoflann.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>

#include "toon/face/deform.h"
#include "toon/face/feature_triangles.h"

namespace toon::expr {
namespace {

using fap::FeaturePointId;

// The grid points of some patches, for a kd-tree.
struct Cloud {
  std::vector<glm::dvec3> points;
  std::vector<std::array<int, 3>> where;  // patch, row, column
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return points[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using Tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3>;

struct Region {
  std::string name;
  RegionGroup group;
  bool eye = false;
  Cloud cloud;
  std::unique_ptr<Tree> tree;
};

RegionGroup groupOfRegion(const std::string& region) {
  return region == "mouth_bottom" || region == "chin" ? RegionGroup::bottom : RegionGroup::top;
}

// Gauss–Newton on the analytic patch: the (u, v) whose point is nearest p, from a start.
void refine(const PatchSolution& patch, bool closed, const glm::dvec3& p, double& u, double& v) {
  const double v_max = closed ? 2 * 3.14159265358979 : 3.14159265358979;
  for (int it = 0; it < 4; ++it) {
    const double h = 1e-5;
    const glm::dvec3 x = evaluate(patch, u, v);
    const glm::dvec3 xu =
        (evaluate(patch, std::min(u + h, 1.0), v) - evaluate(patch, std::max(u - h, 0.0), v)) /
        (std::min(u + h, 1.0) - std::max(u - h, 0.0));
    const glm::dvec3 xv = (evaluate(patch, u, v + h) - evaluate(patch, u, v - h)) / (2 * h);
    const glm::dvec3 r = x - p;
    const double a = glm::dot(xu, xu), b = glm::dot(xu, xv), c = glm::dot(xv, xv);
    const double g0 = glm::dot(xu, r), g1 = glm::dot(xv, r);
    const double det = a * c - b * b;
    if (std::abs(det) < 1e-20) return;
    u = std::clamp(u - (c * g0 - b * g1) / det, 0.0, 1.0);
    v -= (a * g1 - b * g0) / det;
    if (closed) {
      v = std::fmod(v, v_max);
      if (v < 0) v += v_max;
    } else {
      v = std::clamp(v, 0.0, v_max);
    }
  }
}

}  // namespace

namespace {

// The feature points the template and the face both carry: their positions on each.
void sharedLandmarks(const CurveSet& neutral, const RetargetTarget& target,
                     std::vector<glm::dvec3>& on_face, std::vector<glm::dvec3>& on_template) {
  for (const Landmark& l : neutral.landmarks) {
    for (const auto& [id, p] : target.landmarks) {
      if (id == l.point) {
        on_face.push_back(p);
        on_template.push_back(neutral.curve(l.curve)->points[static_cast<size_t>(l.sample)]);
      }
    }
  }
}

// Face → template: the similarity (Umeyama) of the shared landmarks, then, with `prewarp`, a
// radial-basis warp that takes each landmark exactly onto its template twin.
class Alignment {
 public:
  Alignment(const std::vector<glm::dvec3>& on_face, const std::vector<glm::dvec3>& on_template,
            bool prewarp)
      : n_(static_cast<Eigen::Index>(on_face.size())), prewarp_(prewarp) {
    Eigen::Matrix3Xd src(3, n_), dst(3, n_);
    for (Eigen::Index i = 0; i < n_; ++i) {
      for (int k = 0; k < 3; ++k) {
        src(k, i) = on_face[static_cast<size_t>(i)][k];
        dst(k, i) = on_template[static_cast<size_t>(i)][k];
      }
    }
    const Eigen::Matrix4d t = Eigen::umeyama(src, dst, true);
    sr_ = t.topLeftCorner<3, 3>();
    shift_ = t.block<3, 1>(0, 3);
    for (const glm::dvec3& p : on_face)
      centres_.push_back(similarity(p));
    if (!prewarp_) return;
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n_ + 4, n_ + 4);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n_ + 4, 3);
    for (Eigen::Index i = 0; i < n_; ++i) {
      for (Eigen::Index j = 0; j < n_; ++j)
        m(i, j) = glm::length(centres_[static_cast<size_t>(i)] - centres_[static_cast<size_t>(j)]);
      m(i, n_) = m(n_, i) = 1;
      for (int k = 0; k < 3; ++k) {
        m(i, n_ + 1 + k) = m(n_ + 1 + k, i) = centres_[static_cast<size_t>(i)][k];
        rhs(i, k) = on_template[static_cast<size_t>(i)][k] - centres_[static_cast<size_t>(i)][k];
      }
    }
    weights_ = m.fullPivLu().solve(rhs);
  }

  // The similarity's uniform scale (template units per face unit) and its rotation.
  double scale() const { return std::cbrt(sr_.determinant()); }
  glm::dmat3 rotation() const {
    const Eigen::Matrix3d rot = sr_ / scale();
    glm::dmat3 out;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out[j][i] = rot(i, j);
    return out;
  }

  glm::dvec3 operator()(const glm::dvec3& x) const {
    glm::dvec3 y = similarity(x);
    if (!prewarp_) return y;
    const Eigen::MatrixXd& w = weights_;
    glm::dvec3 d(w(n_, 0), w(n_, 1), w(n_, 2));
    for (int k = 0; k < 3; ++k)
      d += glm::dvec3(w(n_ + 1 + k, 0), w(n_ + 1 + k, 1), w(n_ + 1 + k, 2)) * y[k];
    for (Eigen::Index i = 0; i < n_; ++i) {
      const double phi = glm::length(y - centres_[static_cast<size_t>(i)]);
      d += phi * glm::dvec3(w(i, 0), w(i, 1), w(i, 2));
    }
    return y + d;
  }

 private:
  glm::dvec3 similarity(const glm::dvec3& x) const {
    const Eigen::Vector3d y = sr_ * Eigen::Vector3d(x.x, x.y, x.z) + shift_;
    return glm::dvec3(y(0), y(1), y(2));
  }

  Eigen::Index n_;
  bool prewarp_;
  Eigen::Matrix3d sr_;
  Eigen::Vector3d shift_;
  std::vector<glm::dvec3> centres_;
  Eigen::MatrixXd weights_;  // (n + 4) × 3
};

// One kd-tree per template region over its grid points.
std::vector<Region> regionTrees(const CurveSet& neutral, const Surface& surface) {
  std::vector<Region> regions;
  std::map<std::string, size_t> region_index;
  for (const PatchGrid& g : surface.grids) {
    const Patch& patch = neutral.patches[static_cast<size_t>(g.patch)];
    auto [it, fresh] = region_index.emplace(patch.region, regions.size());
    if (fresh) {
      regions.emplace_back();
      regions.back().name = patch.region;
      regions.back().group = groupOfRegion(patch.region);
      regions.back().eye = patch.region.rfind("eye", 0) == 0;
    }
    Region& region = regions[it->second];
    for (int row = 0; row < g.rows; ++row)
      for (int col = 0; col < g.cols; ++col) {
        region.cloud.points.push_back(g.at(row, col));
        region.cloud.where.push_back({g.patch, row, col});
      }
  }
  for (Region& region : regions) {
    region.tree =
        std::make_unique<Tree>(3, region.cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    region.tree->buildIndex();
  }
  return regions;
}

// The template's eye separation (0.6 × the outer eye corners' distance), which sets the reach;
// 0.064 where the template lacks the corners.
double templateEyeSeparation(const CurveSet& neutral) {
  const glm::dvec3* l = nullptr;
  const glm::dvec3* r = nullptr;
  for (const Landmark& lm : neutral.landmarks) {
    if (lm.point == FeaturePointId{3, 7})
      l = &neutral.curve(lm.curve)->points[static_cast<size_t>(lm.sample)];
    if (lm.point == FeaturePointId{3, 12})
      r = &neutral.curve(lm.curve)->points[static_cast<size_t>(lm.sample)];
  }
  return l != nullptr && r != nullptr ? 0.6 * glm::length(*l - *r) : 0.064;
}

// The nearest template surface point to p among the regions of `group` (without the eye regions
// unless `eyes`), refined on its patch; `dist` its distance. m.patch stays < 0 where none.
void nearestMatch(const CurveSet& neutral, const Surface& surface,
                  const std::vector<Region>& regions, const glm::dvec3& p, RegionGroup group,
                  bool eyes, Match& m, double& dist) {
  dist = 1e300;
  for (const Region& region : regions) {
    if (region.group != group || (!eyes && region.eye)) continue;
    unsigned index = 0;
    double d2 = 0;
    region.tree->knnSearch(&p.x, 1, &index, &d2);
    if (d2 < dist) {
      dist = d2;
      const auto& w = region.cloud.where[index];
      const PatchGrid& g = surface.grids[static_cast<size_t>(w[0])];
      m.patch = w[0];
      m.u = g.u[static_cast<size_t>(w[1])];
      m.v = g.v[static_cast<size_t>(w[2])];
    }
  }
  if (m.patch < 0) return;
  const auto patch = static_cast<size_t>(m.patch);
  const bool closed = neutral.curve(neutral.patches[patch].curves[0])->closed;
  refine(surface.patches[patch], closed, p, m.u, m.v);
  dist = glm::length(evaluate(surface.patches[patch], m.u, m.v) - p);
}

}  // namespace

base::Result<Retargeter> Retargeter::create(const CurveSet& neutral, const RetargetTarget& target,
                                            const RetargetOptions& options) {
  Retargeter r;
  r.neutral_ = neutral;
  r.neutral_surface_ = r.solver_.solve(neutral, options.v_split);
  // 1. Landmarks present on both.
  std::vector<glm::dvec3> on_face, on_template;
  sharedLandmarks(neutral, target, on_face, on_template);
  if (on_face.size() < 4) {
    return base::plainError("the face and the template share " + std::to_string(on_face.size()) +
                            " feature points; the alignment needs at least 4");
  }
  // 2. The similarity face → template (Umeyama), then the radial-basis pre-warp.
  const Alignment align(on_face, on_template, options.prewarp);
  r.scale_ = align.scale();
  r.rotation_ = align.rotation();
  // 3. One kd-tree per template region over its grid points.
  const std::vector<Region> regions = regionTrees(neutral, r.neutral_surface_);
  const double reach = options.reach * templateEyeSeparation(neutral);
  // 4. Every point's nearest template point in its group, refined; feathered.
  r.matches_.resize(target.points.size());
  for (size_t i = 0; i < target.points.size(); ++i) {
    const glm::dvec3 aligned = align(target.points[i]);
    if (target.groups[i] == RegionGroup::none) continue;
    Match m;
    double dist = 0;
    nearestMatch(neutral, r.neutral_surface_, regions, aligned, target.groups[i], true, m, dist);
    if (m.patch < 0) continue;
    m.weight = 1.0 - glm::smoothstep(0.0, 1.0, dist / reach);
    const std::string& region = neutral.patches[static_cast<size_t>(m.patch)].region;
    if (region.rfind("eye", 0) == 0 && m.u > 0.5) {
      // Toward the eye region's outer loop, blend into the surrounding patch.
      Match around;
      double d2 = 0;
      nearestMatch(neutral, r.neutral_surface_, regions, aligned, target.groups[i], false, around,
                   d2);
      if (around.patch >= 0) {
        m.blend_patch = around.patch;
        m.blend_u = around.u;
        m.blend_v = around.v;
        m.blend = glm::smoothstep(0.0, 1.0, (m.u - 0.5) / 0.5);
      }
    }
    r.matches_[i] = m;
  }
  return r;
}

base::Result<std::vector<glm::dvec3>> Retargeter::displacements(const CurveSet& expression) {
  if (!sameLayout(expression, neutral_)) {
    return base::Error{expression.expression, 0, 0,
                       "not an expression of this template: its curves or patches differ"};
  }
  return displacements(solver_.solve(expression, 1));
}

std::vector<glm::dvec3> Retargeter::displacements(const Surface& s) const {
  std::vector<glm::dvec3> out(matches_.size(), glm::dvec3(0.0));
  const glm::dmat3 back = glm::transpose(rotation_) / scale_;
  for (size_t i = 0; i < matches_.size(); ++i) {
    const Match& m = matches_[i];
    if (m.patch < 0 || m.weight <= 0) continue;
    auto motion = [&](int patch, double u, double v) {
      return evaluate(s.patches[static_cast<size_t>(patch)], u, v) -
             evaluate(neutral_surface_.patches[static_cast<size_t>(patch)], u, v);
    };
    glm::dvec3 d = motion(m.patch, m.u, m.v);
    if (m.blend_patch >= 0)
      d = (1 - m.blend) * d + m.blend * motion(m.blend_patch, m.blend_u, m.blend_v);
    out[i] = m.weight * (back * d);
  }
  return out;
}

FaceTarget faceTarget(const face::Face& face, const face::Rig& rig) {
  FaceTarget ft;
  RetargetTarget& t = ft.target;
  const auto point = [&](FeaturePointId id) {
    return glm::dvec3(rig.points[face::rigPointIndex(id)]);
  };
  for (const face::ObjectRig& o : rig.objects) {
    ft.object_offset.push_back(t.points.size());
    const face::ObjectKind kind = face.objects[static_cast<size_t>(o.object)].kind;
    for (const glm::vec3& p : o.rest) {
      RegionGroup g = RegionGroup::none;
      if (o.motion == face::ObjectMotion::propagated) {
        switch (kind) {
          case face::ObjectKind::lip_upper:
            g = RegionGroup::top;
            break;
          case face::ObjectKind::lip_lower:
            g = RegionGroup::bottom;
            break;
          case face::ObjectKind::skin:
          case face::ObjectKind::mouth:
            g = face::belowMouthLine(rig, rig.projection(p)) ? RegionGroup::bottom
                                                             : RegionGroup::top;
            break;
          case face::ObjectKind::brow_l:
          case face::ObjectKind::brow_r:
          case face::ObjectKind::nose:
            g = RegionGroup::top;
            break;
          default:
            break;
        }
      }
      t.points.emplace_back(p);
      t.groups.push_back(g);
    }
  }
  ft.point_offset = t.points.size();
  for (int i = 0; i < fap::kFeaturePointCount; ++i) {
    const FeaturePointId id = fap::featurePointAt(i);
    RegionGroup g = RegionGroup::top;
    const bool lower = (id.group == 2 && (id.index == 1 || id.index == 3 || id.index == 8 ||
                                          id.index == 9 || id.index >= 10)) ||
                       (id.group == 8 && (id.index == 2 || id.index == 7 || id.index == 8));
    if (lower) g = RegionGroup::bottom;
    if (id.group == 6 || id.group == 7 || id.group == 10 || id.group == 11 ||
        (id.group == 9 && id.index >= 9 && id.index <= 11) ||
        (id.group == 3 && id.index >= 5 && id.index <= 6))
      g = RegionGroup::none;  // tongue, head, ears, hair line, teeth, pupils
    t.points.push_back(point(id));
    t.groups.push_back(g);
    t.landmarks.emplace_back(id, point(id));
  }
  t.points.push_back(glm::dvec3(rig.points[face::rigPointIndex(face::kGlabella)]));
  t.groups.push_back(RegionGroup::top);
  for (FeaturePointId corner :
       {FeaturePointId{2, 4}, FeaturePointId{2, 5}, FeaturePointId{8, 3}, FeaturePointId{8, 4}}) {
    ft.corner_twins.emplace_back(face::rigPointIndex(corner), t.points.size());
    t.points.push_back(point(corner));
    t.groups.push_back(RegionGroup::bottom);
  }
  return ft;
}

std::vector<glm::dvec3> pointDisplacements(const FaceTarget& target,
                                           const std::vector<glm::dvec3>& displacements,
                                           const std::vector<Match>& matches,
                                           std::vector<bool>& known) {
  assert(displacements.size() == target.target.points.size() &&
         matches.size() == target.target.points.size() &&
         "pointDisplacements: one displacement and one match per target point");
  std::vector<glm::dvec3> out(static_cast<size_t>(face::kRigPointCount), glm::dvec3(0.0));
  known.assign(out.size(), false);
  for (size_t i = 0; i < out.size(); ++i) {
    const size_t at = target.point_offset + i;
    out[i] = displacements[at];
    known[i] = matches[at].patch >= 0 && matches[at].weight > 0;
  }
  for (const auto& [rig_point, twin] : target.corner_twins) {
    if (matches[twin].patch >= 0) out[rig_point] = 0.5 * (out[rig_point] + displacements[twin]);
  }
  return out;
}

fap::Frame fapLine(const face::Rig& rig, const std::vector<glm::dvec3>& d,
                   const std::vector<bool>& known) {
  assert(d.size() == static_cast<size_t>(face::kRigPointCount) && known.size() == d.size() &&
         "fapLine: one displacement and one known flag per rig point");
  using fap::Fap;
  // The FAPs the surface motion can say: jaw, lips, cheeks, nose, brows.
  std::vector<size_t> faps;
  for (size_t f = 2; f < fap::kFapCount; ++f) {
    const fap::FapInfo& info = fap::fapTable()[f];
    if (info.motion != fap::Motion::translation) continue;
    if (info.group == 2 || info.group == 4 || info.group == 5 || info.group == 8 || info.group == 9)
      faps.push_back(f);
  }
  // Columns: the rig points' motion per unit of each FAP (featureDisplacements is linear in them).
  std::vector<size_t> rows;
  for (size_t p = 0; p < d.size(); ++p) {
    if (known[p]) rows.push_back(p);
  }
  const auto nr = static_cast<Eigen::Index>(3 * rows.size());
  const auto nc = static_cast<Eigen::Index>(faps.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(nr, nc);
  Eigen::VectorXd b(nr);
  for (Eigen::Index c = 0; c < nc; ++c) {
    fap::Frame unit;
    unit.values[faps[static_cast<size_t>(c)]] = 1000;
    const auto moved = face::featureDisplacements(rig, unit);
    for (size_t r = 0; r < rows.size(); ++r)
      for (int k = 0; k < 3; ++k)
        a(static_cast<Eigen::Index>(3 * r) + k, c) =
            static_cast<double>(moved[rows[r]][k]) / 1000.0;
  }
  for (size_t r = 0; r < rows.size(); ++r)
    for (int k = 0; k < 3; ++k)
      b(static_cast<Eigen::Index>(3 * r) + k) = d[rows[r]][k];
  // Least squares with a little damping (FAPs no point constrains stay at 0); unidirectional FAPs
  // that come out negative are held at 0 and the rest solved again.
  std::vector<bool> free(faps.size(), true);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nc);
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::MatrixXd ata = a.transpose() * a;
    Eigen::VectorXd atb = a.transpose() * b;
    const double damping = 1e-6 * (ata.trace() / std::max<Eigen::Index>(nc, 1));
    for (Eigen::Index c = 0; c < nc; ++c) {
      ata(c, c) += damping;
      if (!free[static_cast<size_t>(c)]) {
        ata.row(c).setZero();
        ata.col(c).setZero();
        ata(c, c) = 1;
        atb(c) = 0;
      }
    }
    x = ata.ldlt().solve(atb);
    bool changed = false;
    for (Eigen::Index c = 0; c < nc; ++c) {
      if (free[static_cast<size_t>(c)] && x(c) < 0 &&
          fap::fapTable()[faps[static_cast<size_t>(c)]].direction ==
              fap::Direction::unidirectional) {
        free[static_cast<size_t>(c)] = false;
        changed = true;
      }
    }
    if (!changed) break;
  }
  fap::Frame out;
  for (Eigen::Index c = 0; c < nc; ++c) {
    const double v = free[static_cast<size_t>(c)] ? x(c) : 0.0;
    fap::setValue(out, fap::fapTable()[faps[static_cast<size_t>(c)]].fap,
                  static_cast<int32_t>(std::lround(std::clamp(v, -4000.0, 4000.0))));
  }
  // The lids: the lid points' vertical motion in IRISD.
  const double irisd = fap::unitSize(rig.units, fap::Fapu::irisd);
  const std::pair<Fap, FeaturePointId> lids[] = {{Fap::close_t_l_eyelid, {3, 1}},
                                                 {Fap::close_t_r_eyelid, {3, 2}},
                                                 {Fap::close_b_l_eyelid, {3, 3}},
                                                 {Fap::close_b_r_eyelid, {3, 4}}};
  for (const auto& [f, id] : lids) {
    const size_t p = face::rigPointIndex(id);
    if (!known[p] || irisd <= 0) continue;
    const double dy = d[p].y;
    const bool upper = f == Fap::close_t_l_eyelid || f == Fap::close_t_r_eyelid;
    fap::setValue(out, f, static_cast<int32_t>(std::lround((upper ? -dy : dy) / irisd)));
  }
  return out;
}

void setLidFaps(const CurveSet& neutral, const CurveSet& expression, fap::Frame& line) {
  using fap::Fap;
  for (const Patch& patch : neutral.patches) {
    const bool left = patch.region == "eye_l";
    if (!left && patch.region != "eye_r") continue;
    const Curve* rest = neutral.curve(patch.curves[0]);
    const Curve* moved = expression.curve(patch.curves[0]);
    if (rest == nullptr || moved == nullptr || rest->points.size() != moved->points.size() ||
        rest->points.empty())
      continue;
    size_t top = 0, bottom = 0;
    for (size_t j = 1; j < rest->points.size(); ++j) {
      if (rest->points[j].y > rest->points[top].y) top = j;
      if (rest->points[j].y < rest->points[bottom].y) bottom = j;
    }
    const double irisd = (rest->points[top].y - rest->points[bottom].y) / 1024.0;
    if (irisd <= 0) continue;
    const double up_top = moved->points[top].y - rest->points[top].y;
    const double up_bottom = moved->points[bottom].y - rest->points[bottom].y;
    fap::setValue(line, left ? Fap::close_t_l_eyelid : Fap::close_t_r_eyelid,
                  static_cast<int32_t>(std::lround(-up_top / irisd)));
    fap::setValue(line, left ? Fap::close_b_l_eyelid : Fap::close_b_r_eyelid,
                  static_cast<int32_t>(std::lround(up_bottom / irisd)));
  }
}

}  // namespace toon::expr
