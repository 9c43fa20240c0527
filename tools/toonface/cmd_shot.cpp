// toonface shot and toonface sheet: pictures of a face, rendered offscreen to PNG.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <cstdlib>

#include "command.h"
#include "scene_arg.h"
#include "toon/app/camera.h"
#include "toon/fap/expression_lines.h"

namespace toon::cli {
namespace {

constexpr std::string_view kShotHelp =
    "usage:\n"
    "  toonface shot [--face F] [--expr FILE[#LABEL]] [--size WxH] [--yaw DEGREES]\n"
    "                [--background RRGGBB] -o OUT.png|OUT.jpg|-\n"
    "      renders one frame offscreen (EGL; no display needed): the face (pip) neutral, or "
    "showing\n"
    "      the first expression line of FILE (or the one labelled LABEL), turned --yaw degrees\n"
    "      (-180..180); written as PNG or JPEG by the name, or as PNG to standard output (-)\n";

constexpr std::string_view kSheetHelp =
    "usage:\n"
    "  toonface sheet [--face F] [--sets DIR] [--size WxH] [--background RRGGBB]\n"
    "                 -o SHEET.png|SHEET.jpg|-\n"
    "      a labelled contact sheet: neutral, the 15 MPEG-4 visemes and the 6 expressions on the\n"
    "      face (pip), from the viseme and emotion sets in DIR (the bundled generic ones); each\n"
    "      cell WxH (240x240)\n";

// The camera for a scene, or nullopt after saying why (no EGL, a face the renderer refuses).
std::optional<app::Camera> openCamera(const Args& args, const app::Scene& scene,
                                      const render::RenderOptions& options) {
  auto camera = app::Camera::open(scene, options);
  if (!camera) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), camera.error().text().c_str());
    return std::nullopt;
  }
  return std::move(camera.value());
}

bool save(const std::string& path, const render::Image& image) {
  if (base::Status s = render::writeImage(path, image); !s) {
    std::fprintf(stderr, "%s\n", s.error().text().c_str());
    return false;
  }
  // Standard output holds the picture itself.
  if (path != "-") std::printf("%s: %dx%d\n", path.c_str(), image.width, image.height);
  return true;
}

// A usage error where -o is missing or names no picture format; 0 where it is fine.
int checkOut(const Args& args, const std::optional<std::string>& out) {
  if (!out) return usageError(args, "needs -o OUT.png, OUT.jpg or - (see --help)");
  if (auto format = render::imageFormat(*out); !format) {
    return usageError(args, format.error().text());
  }
  return 0;
}

int shot(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kShotHelp.data(), 1, kShotHelp.size(), stdout);
    return 0;
  }
  const SceneArgs scene_args = takeSceneArgs(args);
  const std::optional<std::string> expr = args.option("--expr");
  const std::optional<double> yaw = args.number("--yaw", -180, 180, 0);
  const std::optional<std::string> out = outOption(args);
  if (!args.finish()) return 2;
  if (const int bad = checkOut(args, out); bad != 0) return bad;
  render::RenderOptions options;
  if (!applySize(args, scene_args, options)) return 2;
  options.yaw = static_cast<float>(*yaw * 3.14159265358979 / 180.0);
  std::optional<app::Scene> scene = loadSceneOrSay(scene_args);
  if (!scene) return 1;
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
  auto camera = openCamera(args, *scene, options);
  if (!camera) return 1;
  return save(*out, camera->shoot(frame)) ? 0 : 1;
}

int sheet(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kSheetHelp.data(), 1, kSheetHelp.size(), stdout);
    return 0;
  }
  const SceneArgs scene_args = takeSceneArgs(args);
  const std::optional<std::string> out = outOption(args);
  if (!args.finish()) return 2;
  if (const int bad = checkOut(args, out); bad != 0) return bad;
  render::RenderOptions options;
  options.width = options.height = 240;
  if (!applySize(args, scene_args, options)) return 2;
  std::optional<app::Scene> scene = loadSceneOrSay(scene_args);
  if (!scene) return 1;
  auto camera = openCamera(args, *scene, options);
  if (!camera) return 1;
  return save(*out, app::visemeSheet(*camera, *scene)) ? 0 : 1;
}

}  // namespace

const Command& shotCommand() {
  static const Command c{"shot", "render one frame of a face to PNG, offscreen", kShotHelp, shot};
  return c;
}

const Command& sheetCommand() {
  static const Command c{"sheet", "a labelled contact sheet of the visemes and expressions",
                         kSheetHelp, sheet};
  return c;
}

}  // namespace toon::cli
