// SPDX-License-Identifier: GPL-3.0-or-later
#include "scene_arg.h"

#include <cstdio>

#include "data_dir.h"

namespace toon::cli {

SceneArgs takeSceneArgs(Args& args) {
  SceneArgs s;
  s.face = facePathOf(args.option("--face").value_or(bundledFacePaths()[0]));
  s.sets = args.option("--sets").value_or(bundledSetsPath(s.face));
  s.size = args.option("--size");
  s.background = args.option("--background");
  return s;
}

bool applySize(const Args& args, const SceneArgs& scene_args, render::RenderOptions& options) {
  if (scene_args.size &&
      std::sscanf(scene_args.size->c_str(), "%dx%d", &options.width, &options.height) != 2) {
    usageError(args, "--size must be WIDTHxHEIGHT, e.g. 640x480");
    return false;
  }
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192) {
    usageError(args, "--size must be 16..8192 on each side");
    return false;
  }
  if (scene_args.background) {
    std::string hex = *scene_args.background;
    if (!hex.empty() && hex[0] == '#') hex.erase(0, 1);
    unsigned rgb = 0;
    char end = 0;
    if (hex.size() != 6 || std::sscanf(hex.c_str(), "%6x%c", &rgb, &end) != 1) {
      usageError(args, "--background must be a colour as RRGGBB, e.g. eef2fa");
      return false;
    }
    // sRGB bytes to the renderer's linear-looking floats (it writes them back unchanged)
    options.background = glm::vec3(static_cast<float>((rgb >> 16) & 0xff) / 255.0f,
                                   static_cast<float>((rgb >> 8) & 0xff) / 255.0f,
                                   static_cast<float>(rgb & 0xff) / 255.0f);
  }
  return true;
}

std::optional<double> fpsOption(Args& args) {
  return args.number("--fps", 0.001, 1000.0, 25.0);
}

std::optional<app::Scene> loadSceneOrSay(const SceneArgs& scene_args) {
  auto scene = app::loadScene(scene_args.face, scene_args.sets);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().text().c_str());
    if (scene.error().file == scene_args.face) {
      std::fprintf(stderr, "(the bundled faces, by name or path: toonface face list)\n");
    }
    return std::nullopt;
  }
  return std::move(scene.value());
}

}  // namespace toon::cli
