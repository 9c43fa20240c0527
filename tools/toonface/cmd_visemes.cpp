// toonface visemes convert: the PDE template expressions retargeted onto a face, written as the
// viseme and emotion FAP sets the speech and mood layers play.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "data_dir.h"
#include "scene_arg.h"
#include "toon/app/camera.h"
#include "toon/expr/convert.h"
#include "toon/face/gltf_io.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface visemes convert [--templates DIR] --face F -o DIR [--sheet SHEET.png]\n"
    "                           [--morphs FACE.glb]\n"
    "      builds the PDE surfaces of the template expressions in DIR (the bundled\n"
    "      expressions/templates/generic), retargets them onto face F and writes into -o DIR one\n"
    "      68-value FAP line per viseme (visemes.expr) and per expression (emotions.expr), and\n"
    "      index.txt: where each came from and how well its FAP line, played through the face's\n"
    "      feature-point triangles, reproduces the retargeted shape (mouth region error / MW0).\n"
    "      --sheet renders each retargeted shape beside its FAP-driven one. --morphs writes the\n"
    "      face with the shapes as glTF morph targets (viseme_sil … viseme_U, joy …; sparse where\n"
    "      smaller): skin and lips from the PDE surfaces, lids, lower teeth and tongue from the "
    "rig,\n"
    "      the hair riding the skin beneath it.\n";

int convert(Args& args) {
  const std::string templates =
      args.option("--templates").value_or(dataDir() + "/expressions/templates/generic");
  std::optional<std::string> face_path = args.option("--face");
  if (face_path) face_path = facePathOf(*face_path);
  std::optional<std::string> out = outOption(args);
  const std::optional<std::string> sheet = args.option("--sheet");
  const std::optional<std::string> morphs = args.option("--morphs");
  if (!args.finish()) return 2;
  if (!face_path) return usageError(args, "needs --face F (see --help)");
  if (!out) return usageError(args, "needs -o DIR (see --help)");
  // The face's current sets (or the generic ones) come along unused: convert makes new ones.
  std::optional<app::Scene> scene =
      loadSceneOrSay({*face_path, bundledSetsPath(*face_path), {}, {}});
  if (!scene) return 1;
  auto c = expr::convertTemplates(templates, scene->face, scene->rig);
  if (!c) {
    std::fprintf(stderr, "%s\n", c.error().text().c_str());
    return 1;
  }
  namespace fs = std::filesystem;
  auto written =
      expr::writeConversion(*out, c.value(), scene->rig, fs::path(templates).filename().string(),
                            fs::path(*face_path).filename().string());
  if (!written) {
    std::fprintf(stderr, "%s\n", written.error().text().c_str());
    return 1;
  }
  const expr::ConversionSummary& w = written.value();
  std::printf(
      "%s: %zu visemes and %zu expressions from %s; pose surfaces %.1f ms, retargeting %.1f ms;\n"
      "  FAP lines vs retargeted shapes over the mouth region: mean error up to %.4f MW0, "
      "max %.4f MW0\n",
      out->c_str(), w.visemes, w.emotions, templates.c_str(), c.value().surfaces_ms,
      c.value().retarget_ms, w.worst_mean, w.worst_max);
  if (morphs) {
    const face::Face with = expr::faceWithMorphTargets(scene->face, scene->rig, c.value());
    if (base::Status s = face::saveFace(*morphs, with); !s) {
      std::fprintf(stderr, "%s\n", s.error().text().c_str());
      return 1;
    }
    std::printf("%s: the face with its retargeted shapes as morph targets\n", morphs->c_str());
  }
  if (!sheet) return 0;
  // The sheet: each expression retargeted (left) and FAP-driven (right).
  render::RenderOptions options;
  options.width = options.height = 200;
  auto camera = app::Camera::open(*scene, options);
  if (!camera) {
    std::fprintf(stderr, "%s\n", camera.error().text().c_str());
    return 1;
  }
  std::vector<render::Image> cells;
  std::vector<std::string> labels;
  for (const expr::ConvertedExpression& e : c.value().expressions) {
    cells.push_back(camera.value().shoot(expr::retargetedPose(scene->rig, c.value(), e)));
    labels.push_back(e.target + " pde");
    cells.push_back(camera.value().shoot(e.line));
    labels.push_back(e.target + " fap");
  }
  const render::Image image = app::sheetOf(camera.value(), cells, labels, 8);
  if (base::Status s = render::writeImage(*sheet, image); !s) {
    std::fprintf(stderr, "%s\n", s.error().text().c_str());
    return 1;
  }
  std::printf("%s: %dx%d\n", sheet->c_str(), image.width, image.height);
  return 0;
}

int run(Args& args) {
  return runVerb(args, {{"convert", convert}}, kHelp);
}

}  // namespace

const Command& visemesCommand() {
  static const Command c{"visemes", "retarget the PDE template expressions onto a face: FAP sets",
                         kHelp, run};
  return c;
}

}  // namespace toon::cli
