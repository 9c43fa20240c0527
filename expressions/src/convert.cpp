// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/expr/convert.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "toon/base/atomic_file.h"
#include "toon/base/bounded_file.h"
#include "toon/base/text_reader.h"
#include "toon/face/morph_targets.h"
#include "toon/fap/expression_lines.h"
#include "toon/fap/viseme.h"

namespace toon::expr {
namespace {

// index.txt lists each viseme and expression once or a few times; more is not a template set.
constexpr size_t kMaxIndexBytes = size_t{1} << 20;
constexpr size_t kMaxIndexEntries = 256;

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace

fap::ExpressionSets Conversion::sets() const {
  fap::ExpressionSets s;
  for (const ConvertedExpression& e : expressions) {
    if (auto v = fap::visemeByName(e.target)) s.visemes[static_cast<size_t>(*v)] = e.line;
    if (auto x = fap::expressionByName(e.target)) s.emotions[static_cast<size_t>(*x)] = e.line;
  }
  return s;
}

base::Result<Conversion> convertTemplates(const std::string& folder, const face::Face& face,
                                          const face::Rig& rig, const RetargetOptions& options) {
  // index.txt: "TARGET POSE" per line. It and the poses it names are read only from the folder.
  const std::string index_path = folder + "/index.txt";
  const base::Result<std::string> at = base::resolveInside(folder, "index.txt");
  if (!at) return base::Error{index_path, 0, 0, at.error().message};
  const base::Result<std::string> index_text = base::readFileBounded(at.value(), kMaxIndexBytes);
  if (!index_text) return base::Error{index_path, 0, 0, index_text.error().message};
  std::vector<std::pair<std::string, std::string>> index;
  base::text::LineSource lines(index_text.value(), index_path);
  while (const std::optional<std::string_view> line = lines.next()) {
    const int number = lines.lineNumber();
    if (base::text::isEmptyOrComment(*line)) continue;
    base::text::Tokens t(*line);
    const std::string target(t.next()), pose(t.next());
    if (pose.empty() || !t.next().empty()) {
      return base::Error{index_path, number, 1, "expected 'TARGET POSE', e.g. 'PP B_M_P'"};
    }
    if (!fap::visemeByName(target) && !fap::expressionByName(target)) {
      return base::Error{index_path, number, 1,
                         "'" + target + "' is neither an MPEG-4 viseme nor an expression"};
    }
    if (index.size() >= kMaxIndexEntries) {
      return base::Error{index_path, number, 1,
                         "more than " + std::to_string(kMaxIndexEntries) + " targets"};
    }
    index.emplace_back(target, pose);
  }
  if (lines.error()) return *lines.error();
  // A pose is a file of the folder: "B_M_P" → B_M_P.curves, never a path out of it.
  auto readPose = [&](const std::string& pose) -> base::Result<CurveSet> {
    const std::string shown = folder + "/" + pose + ".curves";
    if (pose.find('/') != std::string::npos) {
      return base::Error{shown, 0, 0, "a pose is a name, not a path: '" + pose + "'"};
    }
    const base::Result<std::string> path = base::resolveInside(folder, pose + ".curves");
    if (!path) return base::Error{shown, 0, 0, path.error().message};
    base::Result<CurveSet> set = readCurveSet(path.value());
    if (!set) {
      base::Error e = set.error();
      e.file = shown;
      return e;
    }
    return set;
  };
  Conversion c;
  auto start = Clock::now();
  auto neutral = readPose("neutral");
  if (!neutral) return neutral.error();
  std::map<std::string, CurveSet> poses;
  for (const auto& [target, pose] : index) {
    if (poses.count(pose) != 0) continue;
    auto set = readPose(pose);
    if (!set) return set.error();
    if (!sameLayout(set.value(), neutral.value())) {
      return base::Error{folder + "/" + pose + ".curves", 0, 0,
                         "its curves or patches differ from neutral.curves"};
    }
    poses.emplace(pose, std::move(set.value()));
  }
  // The poses' surfaces, each solved once (the neutral's, on a finer grid for the kd-trees, is the
  // retargeter's own).
  PdeSolver solver;
  std::map<std::string, Surface> surfaces;
  for (const auto& [name, set] : poses)
    surfaces.emplace(name, solver.solve(set, 1));
  c.surfaces_ms = msSince(start);
  start = Clock::now();
  c.target = faceTarget(face, rig);
  auto retargeter = Retargeter::create(neutral.value(), c.target.target, options);
  if (!retargeter) return retargeter.error();
  c.matches = retargeter.value().matches();
  for (const Patch& p : neutral.value().patches)
    c.patch_regions.push_back(p.region);
  std::map<std::string, std::vector<glm::dvec3>> moved;
  for (const auto& [target, pose] : index) {
    ConvertedExpression e;
    e.target = target;
    e.pose = pose;
    auto it = moved.find(pose);
    if (it == moved.end()) {
      it = moved.emplace(pose, retargeter.value().displacements(surfaces.at(pose))).first;
    }
    e.displacements = it->second;
    std::vector<bool> known;
    const std::vector<glm::dvec3> points =
        pointDisplacements(c.target, e.displacements, c.matches, known);
    e.line = pose == "neutral" ? fap::Frame{} : fapLine(rig, points, known);
    if (pose != "neutral") setLidFaps(neutral.value(), poses.at(pose), e.line);
    for (size_t f = 0; f < fap::kFapCount; ++f)
      e.line.mask.set(f);
    c.expressions.push_back(std::move(e));
  }
  c.retarget_ms = msSince(start);
  return c;
}

MouthFit mouthFit(const face::Rig& rig, const Conversion& c, const ConvertedExpression& e) {
  face::Pose pose = face::restPose(rig);
  face::deform(rig, e.line, pose, false);
  MouthFit f;
  const double mw0 = rig.units.mw0;
  for (size_t o = 0; o < rig.objects.size(); ++o) {
    const face::ObjectRig& obj = rig.objects[o];
    for (size_t v = 0; v < obj.rest.size(); ++v) {
      const size_t at = c.target.object_offset[o] + v;
      const Match& m = c.matches[at];
      if (m.patch < 0 || m.weight < 0.5) continue;
      const std::string& region = c.patch_regions[static_cast<size_t>(m.patch)];
      if (region != "mouth_top" && region != "mouth_bottom") continue;
      const glm::dvec3 want = glm::dvec3(obj.rest[v]) + e.displacements[at];
      const double err = glm::length(glm::dvec3(pose.positions[o][v]) - want) / mw0;
      f.mean += err;
      f.max = std::max(f.max, err);
      ++f.vertices;
    }
  }
  if (f.vertices > 0) f.mean /= static_cast<double>(f.vertices);
  return f;
}

base::Result<ConversionSummary> writeConversion(const std::string& folder, const Conversion& c,
                                                const face::Rig& rig,
                                                const std::string& templates_name,
                                                const std::string& face_name) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  std::vector<fap::ExpressionLine> visemes, emotions;
  std::string index = "# written by toonface visemes convert: templates " + templates_name +
                      " onto " + face_name +
                      "\n# target pose  mouth-region error of the FAP line / MW0: mean max\n";
  ConversionSummary summary;
  for (const ConvertedExpression& e : c.expressions) {
    (fap::visemeByName(e.target) ? visemes : emotions).push_back({e.line, e.target});
    const MouthFit f = mouthFit(rig, c, e);
    char row[160];
    std::snprintf(row, sizeof row, "%-9s %-9s %.4f %.4f\n", e.target.c_str(), e.pose.c_str(),
                  f.mean, f.max);
    index += row;
    summary.worst_mean = std::max(summary.worst_mean, f.mean);
    summary.worst_max = std::max(summary.worst_max, f.max);
  }
  for (const auto& [name, lines] :
       {std::pair{"visemes.expr", &visemes}, {"emotions.expr", &emotions}}) {
    if (base::Status s = fap::writeExpressionLines(folder + "/" + name, *lines); !s)
      return s.error();
  }
  if (base::Status s = base::writeFileAtomic(folder + "/index.txt", index); !s) return s.error();
  summary.visemes = visemes.size();
  summary.emotions = emotions.size();
  return summary;
}

face::Face faceWithMorphTargets(const face::Face& face, const face::Rig& rig, const Conversion& c) {
  face::Face with = face;
  std::optional<size_t> skin;
  for (size_t o = 0; o < rig.objects.size(); ++o) {
    if (with.objects[static_cast<size_t>(rig.objects[o].object)].kind == face::ObjectKind::skin)
      skin = o;
  }
  // Each hair vertex's nearest skin vertex (rig order), found once.
  std::vector<std::vector<size_t>> nearest(rig.objects.size());
  for (size_t o = 0; o < rig.objects.size() && skin; ++o) {
    if (with.objects[static_cast<size_t>(rig.objects[o].object)].kind != face::ObjectKind::hair)
      continue;
    const std::vector<glm::vec3>& s = rig.objects[*skin].rest;
    for (const glm::vec3& p : rig.objects[o].rest) {
      size_t best = 0;
      float best_d = INFINITY;
      for (size_t v = 0; v < s.size(); ++v) {
        const float d = glm::dot(s[v] - p, s[v] - p);
        if (d < best_d) {
          best_d = d;
          best = v;
        }
      }
      nearest[o].push_back(best);
    }
  }
  std::vector<std::vector<face::MorphTarget>> targets(rig.objects.size());
  std::vector<bool> moves(rig.objects.size(), false);
  face::Pose pose = face::restPose(rig);
  for (const ConvertedExpression& e : c.expressions) {
    const std::optional<fap::Viseme> viseme = fap::visemeByName(e.target);
    if (!viseme && e.target == "neutral") continue;
    const bool still = e.pose == "neutral";
    face::deform(rig, e.line, pose, false);
    std::vector<std::vector<glm::vec3>> rig_order(rig.objects.size());
    for (size_t o = 0; o < rig.objects.size(); ++o) {
      const face::ObjectRig& obj = rig.objects[o];
      std::vector<glm::vec3>& d = rig_order[o];
      d.assign(obj.rest.size(), glm::vec3(0.0f));
      if (still) continue;
      const bool by_rig = obj.motion == face::ObjectMotion::eyelid ||
                          obj.motion == face::ObjectMotion::jaw ||
                          obj.motion == face::ObjectMotion::tongue;
      for (size_t v = 0; v < obj.rest.size(); ++v) {
        d[v] = by_rig ? pose.positions[o][v] - obj.rest[v]
                      : glm::vec3(e.displacements[c.target.object_offset[o] + v]);
      }
    }
    for (size_t o = 0; o < rig.objects.size(); ++o) {
      for (size_t v = 0; v < nearest[o].size(); ++v)
        rig_order[o][v] = rig_order[*skin][nearest[o][v]];
    }
    for (size_t o = 0; o < rig.objects.size(); ++o) {
      const face::ObjectRig& obj = rig.objects[o];
      const size_t count = with.objects[static_cast<size_t>(obj.object)].positions.size();
      face::MorphTarget t{viseme ? face::avatarVisemeName(*viseme) : e.target, e.target,
                          std::vector<glm::vec3>(count, glm::vec3(0.0f))};
      for (size_t v = 0; v < obj.rest.size(); ++v) {
        t.deltas[obj.source[v]] = rig_order[o][v];
        moves[o] = moves[o] || rig_order[o][v] != glm::vec3(0.0f);
      }
      targets[o].push_back(std::move(t));
    }
  }
  for (size_t o = 0; o < rig.objects.size(); ++o) {
    if (moves[o]) with.objects[static_cast<size_t>(rig.objects[o].object)].morphs = targets[o];
  }
  return with;
}

face::Pose retargetedPose(const face::Rig& rig, const Conversion& c, const ConvertedExpression& e) {
  face::Pose pose = face::restPose(rig);
  for (size_t o = 0; o < rig.objects.size(); ++o) {
    const face::ObjectRig& obj = rig.objects[o];
    for (size_t v = 0; v < obj.rest.size(); ++v)
      pose.positions[o][v] =
          obj.rest[v] + glm::vec3(e.displacements[c.target.object_offset[o] + v]);
    face::deformedNormals(obj, pose.positions[o], glm::mat3(1.0f), pose.normals[o]);
  }
  return pose;
}

}  // namespace toon::expr
