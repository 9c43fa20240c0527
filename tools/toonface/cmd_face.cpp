// toonface face: check and edit faces.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "command.h"
#include "data_dir.h"
#include "toon/base/json_string.h"
#include "toon/face/face_check.h"
#include "toon/face/face_edit.h"
#include "toon/face/face_fit.h"
#include "toon/face/face_prepare.h"
#include "toon/face/gltf_io.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface face check [--points] [FILE...]\n"
    "      the objects recognised, every feature point present and missing (required ones keep\n"
    "      the face from being animated; docs/faces.md lists them), FAPU, how each object's\n"
    "      vertices are bound, and warnings for what the face cannot do (no lids: no blink;\n"
    "      lips fused or no mouth cavity: no open mouth; no eyeballs: no gaze; no teeth or\n"
    "      tongue); exit 0 with warnings, 1 where a face cannot be animated (the bundled faces\n"
    "      when no FILE is given). --points lists each point's object and position\n"
    "  toonface face prepare IN -o OUT [--keep-lips] [--no-cavity] [--no-lids] [--teeth]\n"
    "      makes a head that was not built for toonface (a scan: lips fused, no lids) speak:\n"
    "      cuts the lip line along the mouth's feature points, adds a mouth cavity and lids\n"
    "      over the eyes where there are none (--teeth: teeth too, between 9.8-9.11), checks\n"
    "      the result and writes it\n"
    "  toonface face fit IN -o OUT [--hint FP=X,Y,Z ...]\n"
    "      proposes the 84 feature points on a head mesh from the bundled faces' layout, fitted\n"
    "      to the hints (e.g. 3.5, 3.6 the pupils, 9.3 the nose tip, 8.3, 8.4 the lip corners;\n"
    "      metres, face space) or, with none, to the skin's bounds, the eyeballs and the nose\n"
    "  toonface face fit --report\n"
    "      how well fit finds the bundled faces' own points, each from the other faces' layout:\n"
    "      mean and max error in ES0 per feature-point group, with 0 and 5 hints\n"
    "  toonface face edit IN --move FP=DX,DY,DZ [--move ...] -o OUT\n"
    "      a new face with feature points moved (metres, +x the face's left, +y up, +z\n"
    "      forward) and the meshes following them through the same triangles as the FAPs\n"
    "  toonface face list                  the bundled faces\n"
    "\n"
    "Faces are glTF 2.0 (.glb, .gltf); docs/faces.md says how objects and feature points are "
    "named.\n";

const char* motionName(face::ObjectMotion m) {
  switch (m) {
    case face::ObjectMotion::fixed:
      return "fixed";
    case face::ObjectMotion::propagated:
      return "propagated";
    case face::ObjectMotion::eyeball:
      return "eyeball";
    case face::ObjectMotion::eyelid:
      return "eyelid";
    case face::ObjectMotion::jaw:
      return "jaw";
    case face::ObjectMotion::tongue:
      return "tongue";
  }
  return "?";
}

// face check's report of one face as a JSON object.
void printReportJson(const std::string& path, const face::FaceReport& r) {
  std::printf("{\"face\": %s, \"animatable\": %s, \"feature_points\": %zu, \"missing\": [",
              base::jsonString(path).c_str(), r.animatable() ? "true" : "false", r.present.size());
  const char* sep = "";
  for (auto id : r.missing) {
    std::printf("%s%s", sep, base::jsonString(fap::featurePointName(id)).c_str());
    sep = ", ";
  }
  std::printf(
      "],\n  \"fapu\": {\"IRISD0\": %.6g, \"ES0\": %.6g, \"ENS0\": %.6g, \"MNS0\": %.6g, "
      "\"MW0\": %.6g},\n  \"objects\": [",
      r.units.irisd0, r.units.es0, r.units.ens0, r.units.mns0, r.units.mw0);
  sep = "";
  for (const face::ObjectReport& o : r.objects) {
    const std::string_view kind =
        o.kind == face::ObjectKind::extra ? "extra" : face::objectKindName(o.kind);
    std::printf(
        "%s\n   {\"name\": %s, \"kind\": %s, \"motion\": \"%s\", \"vertices\": %zu, "
        "\"triangles\": %zu, \"inside\": %zu, \"faded\": %zu, \"still\": %zu}",
        sep, base::jsonString(o.name).c_str(), base::jsonString(kind).c_str(), motionName(o.motion),
        o.vertices, o.triangles, o.inside, o.faded, o.still);
    sep = ",";
  }
  std::printf("],\n  \"problems\": [");
  sep = "";
  for (const std::string& p : r.problems) {
    std::printf("%s%s", sep, base::jsonString(p).c_str());
    sep = ", ";
  }
  std::printf("],\n  \"missing_points\": [");
  sep = "";
  for (const face::MissingPoint& m : r.missing_points) {
    std::printf("%s{\"point\": %s, \"required\": %s, \"role\": %s}", sep,
                base::jsonString(fap::featurePointName(m.id)).c_str(),
                m.required ? "true" : "false", base::jsonString(m.role).c_str());
    sep = ", ";
  }
  std::printf("],\n  \"warnings\": [");
  sep = "";
  for (const std::string& w : r.warnings) {
    std::printf("%s%s", sep, base::jsonString(w).c_str());
    sep = ", ";
  }
  std::printf("]}");
}

// Prints each feature point with its object and face-space position.
void printPoints(const face::Face& f) {
  for (int i = 0; i < fap::kFeaturePointCount; ++i) {
    if (!f.points.present[static_cast<size_t>(i)]) continue;
    const int o = f.point_object[static_cast<size_t>(i)];
    const auto& p = f.points.position[static_cast<size_t>(i)];
    std::printf("  fp %-5s %-16s %10.6f %10.6f %10.6f\n",
                fap::featurePointName(fap::featurePointAt(i)).c_str(),
                o >= 0 ? f.objects[static_cast<size_t>(o)].name.c_str() : "-",
                static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2]));
  }
}

int check(Args& args) {
  const bool points = args.flag("--points");
  std::vector<std::string> paths = args.rest();
  if (!args.finish()) return 2;
  if (paths.empty()) paths = bundledFacePaths();
  int failed = 0;
  const bool json = globalOptions().json;
  if (json) std::printf("[");
  for (size_t i = 0; i < paths.size(); ++i) {
    const std::string& path = paths[i];
    if (json) std::printf("%s\n ", i == 0 ? "" : ",");
    auto face = face::loadFace(path);
    if (!face) {
      if (json) {
        const base::Error& e = face.error();
        std::printf("{\"face\": %s, \"animatable\": false, \"error\": %s}",
                    base::jsonString(path).c_str(), base::jsonString(e.text()).c_str());
      } else {
        std::printf("%s\n", face.error().text().c_str());
      }
      ++failed;
      continue;
    }
    const face::FaceReport r = face::checkFace(face.value());
    if (json) {
      printReportJson(path, r);
      failed += r.animatable() ? 0 : 1;
      continue;
    }
    std::printf("%s: %zu objects, %zu of 84 feature points\n", path.c_str(), r.objects.size(),
                r.present.size());
    std::printf("  %-16s %-13s %-10s %8s %9s %7s %7s %7s\n", "object", "kind", "motion", "vertices",
                "triangles", "inside", "faded", "still");
    for (const face::ObjectReport& o : r.objects) {
      const std::string_view kind =
          o.kind == face::ObjectKind::extra ? "(extra)" : face::objectKindName(o.kind);
      std::printf("  %-16s %-13.*s %-10s %8zu %9zu", o.name.c_str(), static_cast<int>(kind.size()),
                  kind.data(), motionName(o.motion), o.vertices, o.triangles);
      if (o.motion == face::ObjectMotion::propagated) {
        std::printf(" %7zu %7zu %7zu\n", o.inside, o.faded, o.still);
      } else {
        std::printf("  %s\n", "(all bound)");
      }
    }
    for (const bool required : {true, false}) {
      std::string list;
      size_t n = 0;
      for (const face::MissingPoint& m : r.missing_points) {
        if (m.required != required) continue;
        list += " " + fap::featurePointName(m.id);
        ++n;
      }
      if (n > 0) {
        std::printf("  missing, %s (%zu):%s\n",
                    required ? "required (FAPU, head pivot, triangle corners)" : "optional", n,
                    list.c_str());
      }
    }
    if (points) printPoints(face.value());
    for (const std::string& w : r.warnings)
      std::printf("%s: warning: %s\n", path.c_str(), w.c_str());
    if (r.animatable()) {
      std::printf("  FAPU: IRISD0 %.4f  ES0 %.4f  ENS0 %.4f  MNS0 %.4f  MW0 %.4f (model units)\n",
                  r.units.irisd0, r.units.es0, r.units.ens0, r.units.mns0, r.units.mw0);
      if (r.warnings.empty()) {
        std::printf("%s: ok, can be animated\n", path.c_str());
      } else {
        std::printf("%s: ok, can be animated, with %zu warnings\n", path.c_str(),
                    r.warnings.size());
      }
    } else {
      for (const std::string& p : r.problems)
        std::printf("%s: cannot be animated: %s\n", path.c_str(), p.c_str());
      ++failed;
    }
  }
  if (json) std::printf("\n]\n");
  return failed > 0 ? 1 : 0;
}

// "FP=X,Y,Z" as a point and a finite vector, or nullopt.
std::optional<std::pair<fap::FeaturePointId, glm::vec3>> pointValue(const std::string& word) {
  const size_t eq = word.find('=');
  const std::optional<fap::FeaturePointId> id =
      eq == std::string::npos ? std::nullopt : fap::featurePointByName(word.substr(0, eq));
  glm::vec3 v(0);
  char c1 = 0, c2 = 0;
  std::istringstream in(eq == std::string::npos ? std::string() : word.substr(eq + 1));
  in >> v.x >> c1 >> v.y >> c2 >> v.z;
  if (!id || !in || c1 != ',' || c2 != ',' || !in.eof()) return std::nullopt;
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return std::nullopt;
  return std::pair{*id, v};
}

int edit(Args& args) {
  std::vector<face::PointMove> moves;
  while (std::optional<std::string> m = args.option("--move")) {
    const auto mv = pointValue(*m);
    if (!mv) {
      return usageError(args, "--move " + *m + ": expected FP=DX,DY,DZ, e.g. 4.3=0,0.004,0");
    }
    moves.push_back({mv->first, mv->second});
  }
  std::optional<std::string> out = outOption(args);
  std::optional<std::string> in = args.shift();
  if (!args.finish()) return 2;
  if (!in || !out) return usageError(args, "needs IN and -o OUT (see --help)");
  if (moves.empty()) return usageError(args, "needs at least one --move FP=DX,DY,DZ");
  auto face = face::loadFace(*in);
  if (!face) {
    std::fprintf(stderr, "%s\n", face.error().text().c_str());
    return 1;
  }
  auto edited = face::editedFace(face.value(), moves);
  if (!edited) {
    std::fprintf(stderr, "%s\n", edited.error().text().c_str());
    return 1;
  }
  if (base::Status saved = face::saveFace(*out, edited.value()); !saved) {
    std::fprintf(stderr, "%s\n", saved.error().text().c_str());
    return 1;
  }
  std::printf("%s: %zu feature points moved\n", out->c_str(), moves.size());
  return 0;
}

int prepare(Args& args) {
  face::PrepareOptions options;
  options.cut_lips = !args.flag("--keep-lips");
  options.add_cavity = !args.flag("--no-cavity");
  options.add_lids = !args.flag("--no-lids");
  options.add_teeth = args.flag("--teeth");
  std::optional<std::string> out = outOption(args);
  std::optional<std::string> in = args.shift();
  if (!args.finish()) return 2;
  if (!in || !out) return usageError(args, "needs IN and -o OUT (see --help)");
  auto face = face::loadFace(*in);
  if (!face) {
    std::fprintf(stderr, "%s\n", face.error().text().c_str());
    return 1;
  }
  face::PrepareReport report;
  auto prepared = face::preparedFace(face.value(), options, &report);
  if (!prepared) {
    std::fprintf(stderr, "%s\n", prepared.error().text().c_str());
    return 1;
  }
  if (base::Status saved = face::saveFace(*out, prepared.value()); !saved) {
    std::fprintf(stderr, "%s\n", saved.error().text().c_str());
    return 1;
  }
  for (const std::string& n : report.notes)
    std::printf("%s: %s\n", out->c_str(), n.c_str());
  const face::FaceReport r = face::checkFace(prepared.value());
  for (const std::string& w : r.warnings)
    std::printf("%s: warning: %s\n", out->c_str(), w.c_str());
  std::printf("%s: prepared, can be animated%s\n", out->c_str(),
              r.warnings.empty()
                  ? ""
                  : (", with " + std::to_string(r.warnings.size()) + " warnings").c_str());
  return 0;
}

// face fit --report: each bundled face's points found from the others' layout, error per group.
int fitReport() {
  const std::vector<std::string> paths = bundledFacePaths();
  std::printf("%-6s %5s %5s %6s %8s %8s\n", "face", "hints", "group", "points", "mean/ES0",
              "max/ES0");
  std::map<int, std::pair<double, int>> overall;  // hints → (sum of means, faces)
  for (const std::string& path : paths) {
    auto truth = face::loadFace(path);
    if (!truth) {
      std::fprintf(stderr, "%s\n", truth.error().text().c_str());
      return 1;
    }
    auto tmpl = bundledPointTemplate(path);
    if (!tmpl) {
      std::fprintf(stderr, "%s\n", tmpl.error().text().c_str());
      return 1;
    }
    const base::Result<fap::FapUnits> units = fap::fapUnits(truth.value().points);
    if (!units) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), units.error().message.c_str());
      return 1;
    }
    const double es0 = units.value().es0;
    face::Face blank = truth.value();
    blank.points.present.reset();
    const std::string name = truth.value().name;
    for (int n_hints : {0, 5}) {
      std::vector<face::PointHint> hints;
      for (int k = 0; k < n_hints; ++k) {
        const fap::FeaturePointId id = face::kFitAnchors[static_cast<size_t>(k)];
        hints.push_back({id, face::pointPosition(truth.value(), id)});
      }
      auto fitted = face::fittedFace(blank, tmpl.value(), hints);
      if (!fitted) {
        std::fprintf(stderr, "%s\n", fitted.error().text().c_str());
        return 1;
      }
      std::map<int, std::vector<double>> by_group;
      for (int i = 0; i < fap::kFeaturePointCount; ++i) {
        const fap::FeaturePointId id = fap::featurePointAt(i);
        const glm::vec3 a = face::pointPosition(truth.value(), id);
        const glm::vec3 b = face::pointPosition(fitted.value(), id);
        const double e = static_cast<double>(glm::length(a - b)) / es0;
        by_group[id.group].push_back(e);
        by_group[0].push_back(e);
      }
      for (const auto& [group, errors] : by_group) {
        double sum = 0, max = 0;
        for (double e : errors) {
          sum += e;
          max = std::max(max, e);
        }
        const double mean = sum / static_cast<double>(errors.size());
        std::printf("%-6s %5d %5s %6zu %8.3f %8.3f\n", name.c_str(), n_hints,
                    group == 0 ? "all" : std::to_string(group).c_str(), errors.size(), mean, max);
        if (group == 0) {
          overall[n_hints].first += mean;
          ++overall[n_hints].second;
        }
      }
    }
  }
  for (const auto& [n, sum] : overall) {
    std::printf("mean error with %d hints over the %d faces: %.3f ES0\n", n, sum.second,
                sum.first / sum.second);
  }
  return 0;
}

int fit(Args& args) {
  std::vector<face::PointHint> hints;
  while (std::optional<std::string> h = args.option("--hint")) {
    const auto hv = pointValue(*h);
    if (!hv) {
      return usageError(args,
                        "--hint " + *h + ": expected FP=X,Y,Z (metres), e.g. 9.3=0,-0.018,0.103");
    }
    hints.push_back({hv->first, hv->second});
  }
  const bool report = args.flag("--report");
  std::optional<std::string> out = outOption(args);
  std::optional<std::string> in = args.shift();
  if (!args.finish()) return 2;
  if (report) {
    if (in || out || !hints.empty()) return usageError(args, "--report takes no IN, OUT or hints");
    return fitReport();
  }
  if (!in || !out) return usageError(args, "needs IN and -o OUT (see --help)");
  auto face = face::loadFace(*in);
  if (!face) {
    std::fprintf(stderr, "%s\n", face.error().text().c_str());
    return 1;
  }
  auto tmpl = bundledPointTemplate("");
  if (!tmpl) {
    std::fprintf(stderr, "%s\n", tmpl.error().text().c_str());
    return 1;
  }
  face::FitReport rep;
  auto fitted = face::fittedFace(face.value(), tmpl.value(), hints, &rep);
  if (!fitted) {
    std::fprintf(stderr, "%s\n", fitted.error().text().c_str());
    return 1;
  }
  if (base::Status saved = face::saveFace(*out, fitted.value()); !saved) {
    std::fprintf(stderr, "%s\n", saved.error().text().c_str());
    return 1;
  }
  for (const std::string& a : rep.anchors)
    std::printf("%s: anchor %s\n", out->c_str(), a.c_str());
  std::printf(
      "%s: 84 feature points proposed from %d hints; check them (face check --points) "
      "and move any that are off (face edit, or the editor's face tab)\n",
      out->c_str(), rep.hints);
  return 0;
}

int list(Args& args) {
  if (!args.finish()) return 2;
  for (const std::string& p : bundledFacePaths())
    std::printf("%s\n", p.c_str());
  return 0;
}

int run(Args& args) {
  return runVerb(
      args, {{"check", check}, {"edit", edit}, {"fit", fit}, {"list", list}, {"prepare", prepare}},
      kHelp);
}

}  // namespace

const Command& faceCommand() {
  static const Command c{
      "face", "check faces, prepare and fit heads, make new faces by moving feature points", kHelp,
      run};
  return c;
}

}  // namespace toon::cli
