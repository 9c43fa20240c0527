// toonface shot: one frame of a face, rendered offscreen to PNG.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <cstdlib>

#include "command.h"
#include "data_dir.h"
#include "toon/face/gltf_io.h"
#include "toon/fap/expression_lines.h"
#include "toon/render/offscreen.h"
#include "toon/render/renderer.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface shot [--face F] [--expr FILE[#LABEL]] [--size WxH] [--yaw DEGREES] -o OUT.png\n"
    "      renders one frame offscreen (EGL; no display needed): the face (pip) neutral, or "
    "showing\n"
    "      the first expression line of FILE (or the one labelled LABEL)\n";

int run(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kHelp.data(), 1, kHelp.size(), stdout);
    return 0;
  }
  const std::string face_path = args.option("--face").value_or(bundledFacePaths()[0]);
  const std::optional<std::string> expr = args.option("--expr");
  const std::optional<std::string> size = args.option("--size");
  const std::optional<std::string> yaw = args.option("--yaw");
  std::optional<std::string> out = args.option("-o");
  if (!out) out = args.option("--out");
  if (!args.finish()) return 2;
  if (!out) return usageError(args, "needs -o OUT.png (see --help)");
  render::RenderOptions options;
  if (size && std::sscanf(size->c_str(), "%dx%d", &options.width, &options.height) != 2) {
    return usageError(args, "--size must be WIDTHxHEIGHT, e.g. 640x480");
  }
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192) {
    return usageError(args, "--size must be 16..8192 on each side");
  }
  if (yaw) options.yaw = static_cast<float>(std::atof(yaw->c_str()) * 3.14159265358979 / 180.0);
  auto face = face::loadFace(face_path);
  if (!face) {
    std::fprintf(stderr, "%s\n(the bundled faces: toonface face list)\n",
                 face.error().text().c_str());
    return 1;
  }
  auto rig = face::buildRig(face.value());
  if (!rig) {
    std::fprintf(stderr, "%s\n", rig.error().text().c_str());
    return 1;
  }
  fap::Frame frame;
  if (expr) {
    const auto [file, label] = fap::parseExpressionRef(*expr);
    auto lines = fap::readExpressionLines(file);
    if (!lines) {
      std::fprintf(stderr, "%s\n", lines.error().text().c_str());
      return 1;
    }
    const fap::ExpressionLine* chosen = fap::findExpression(lines.value(), label);
    if (chosen == nullptr) {
      std::fprintf(stderr, "%s: no expression%s\n", file.c_str(),
                   label.empty() ? "" : (" labelled " + label).c_str());
      return 1;
    }
    frame = chosen->frame;
  }
  auto context = render::OffscreenContext::create();
  if (!context) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), context.error().text().c_str());
    return 1;
  }
  auto renderer = render::Renderer::create(face.value(), rig.value(), options);
  if (!renderer) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), renderer.error().text().c_str());
    return 1;
  }
  face::Pose pose = face::restPose(rig.value());
  face::deform(rig.value(), frame, pose);
  renderer.value()->draw(pose);
  if (fap::Status s =
          render::writePng(*out, options.width, options.height, renderer.value()->pixels());
      !s) {
    std::fprintf(stderr, "%s\n", s.error().text().c_str());
    return 1;
  }
  std::printf("%s: %dx%d\n", out->c_str(), options.width, options.height);
  return 0;
}

}  // namespace

const Command& shotCommand() {
  static const Command c{"shot", "render one frame of a face to PNG, offscreen", kHelp, run};
  return c;
}

}  // namespace toon::cli
