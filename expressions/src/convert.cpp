// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/expr/convert.h"

#include <chrono>
#include <fstream>
#include <map>

#include "toon/fap/text_reader.h"

namespace toon::expr {
namespace {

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

fap::Result<Conversion> convertTemplates(const std::string& folder, const face::Face& face,
                                         const face::Rig& rig, const RetargetOptions& options) {
  // index.txt: "TARGET POSE" per line.
  const std::string index_path = folder + "/index.txt";
  std::ifstream in(index_path);
  if (!in) return fap::Error{index_path, 0, 0, "cannot open"};
  std::vector<std::pair<std::string, std::string>> index;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (fap::text::isEmptyOrComment(line)) continue;
    fap::text::Tokens t(line);
    const std::string target(t.next()), pose(t.next());
    if (pose.empty() || !t.next().empty()) {
      return fap::Error{index_path, number, 1, "expected 'TARGET POSE', e.g. 'PP B_M_P'"};
    }
    if (!fap::visemeByName(target) && !fap::expressionByName(target)) {
      return fap::Error{index_path, number, 1,
                        "'" + target + "' is neither an MPEG-4 viseme nor an expression"};
    }
    index.emplace_back(target, pose);
  }
  Conversion c;
  auto start = Clock::now();
  auto neutral = readCurveSet(folder + "/neutral.curves");
  if (!neutral) return neutral.error();
  std::map<std::string, CurveSet> poses;
  for (const auto& [target, pose] : index) {
    if (poses.count(pose) != 0) continue;
    auto set = readCurveSet(folder + "/" + pose + ".curves");
    if (!set) return set.error();
    if (!sameLayout(set.value(), neutral.value())) {
      return fap::Error{folder + "/" + pose + ".curves", 0, 0,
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
    for (size_t f = 0; f < fap::kFapCount; ++f)
      e.line.mask.set(f);
    c.expressions.push_back(std::move(e));
  }
  c.retarget_ms = msSince(start);
  return c;
}

}  // namespace toon::expr
