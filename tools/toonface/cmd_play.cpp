// toonface play: a .fap stream, a .anim animation or expression lines on a face, in a window or
// rendered offline.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "scene_arg.h"
#include "toon/anim/animator.h"
#include "toon/anim/fap_source.h"
#include "toon/anim/layers.h"
#include "toon/app/player.h"
#include "toon/app/take.h"
#include "toon/fap/expression_lines.h"
#include "toon/talk/limits.h"
#include "toon/talk/staging.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface play FILE [--face F] [--out OUT.mp4|OUT.fap|OUT.glb|OUT.html|OUT.tsv|DIR/]\n"
    "                [--fps N] [--size WxH] [--mood M] [--intensity 0..1.5]\n"
    "                [--background RRGGBB] [--idle] [--hold SECONDS]\n"
    "      plays FILE on the face (pip): a .fap stream at its own frame rate, a .anim animation,\n"
    "      or an .expr file (one line is held for --hold seconds, 2; several play at --fps)\n"
    "      In a window where there is a display; otherwise, or with --out, rendered offline to\n"
    "      OUT.mp4 (H.264 via ffmpeg; .mkv, .mov), OUT.fap (the FAP stream, every FAP on every\n"
    "      frame), OUT.glb (animated glTF), OUT.html (a web page playing it), OUT.tsv or .json\n"
    "      (Rhubarb mouth cues) or DIR/frame_00000.png…\n"
    "      (a name ending in /, or an existing folder), duration × fps frames (fps: the\n"
    "      stream's, else --fps, 25). --mood joy|sadness|anger|fear|disgust|surprise lays an\n"
    "      expression over it at --intensity × its emotion set (1.2 by default, a cartoon's\n"
    "      overstatement; 1 the set as made); --idle adds blinks, glances and head motion.\n";

int run(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kHelp.data(), 1, kHelp.size(), stdout);
    return 0;
  }
  const SceneArgs scene_args = takeSceneArgs(args);
  std::optional<std::string> out = outOption(args);
  const std::optional<double> fps_option = fpsOption(args);
  const std::optional<std::string> mood = args.option("--mood");
  const std::optional<double> intensity =
      args.number("--intensity", 0, anim::kMaxExaggeration, talk::kDefaultMoodIntensity);
  const std::optional<double> hold = args.number("--hold", 0.001, 3600, 2.0);
  const bool idle = args.flag("--idle");
  const std::optional<std::string> file = args.shift();
  if (!args.finish()) return 2;
  if (out) {
    if (auto format = app::takeFormat(*out); !format)
      return usageError(args, format.error().text());
  }
  if (!file) return usageError(args, "needs a FILE to play (see --help)");
  render::RenderOptions options;
  if (!applySize(args, scene_args, options)) return 2;
  const double hold_s = *hold;

  anim::Animator animator;
  animator.idle_on = idle;
  double fps = *fps_option;
  auto source = anim::readFapSource(*file, fps);
  if (!source) {
    std::fprintf(stderr, "%s\n", source.error().text().c_str());
    return 1;
  }
  // A .fap stream plays at its own rate.
  if (source.value().format == anim::FapSourceFormat::fap) {
    fps = std::get<fap::Stream>(source.value().source).fps;
  }
  animator.base = std::move(source.value().source);
  double duration = anim::duration(animator.base);
  if (std::holds_alternative<fap::Frame>(animator.base)) duration = hold_s;
  std::optional<app::Scene> scene = loadSceneOrSay(scene_args);
  if (!scene) return 1;
  if (mood) {
    const std::optional<fap::Expression> e = fap::expressionByName(*mood);
    if (!e || *e == fap::Expression::neutral) {
      return usageError(args, "--mood must be one of joy sadness anger fear disgust surprise");
    }
    talk::setMood(animator, scene->sets, e, static_cast<float>(*intensity), 0.0, duration);
  }
  const app::Sampler sampler = [&animator](double t) { return anim::frameAt(animator, t); };

  if (!out) {
    out = app::headlessTakePath(std::filesystem::path(*file).stem().string());
    if (out) notice(args, "no display; rendering to " + *out + " instead");
  }
  if (out) {
    app::Take take;
    take.scene = &*scene;
    take.sample = sampler;
    take.duration = duration;
    take.fps = fps;
    take.render = options;
    take.label = "play";
    auto r = app::writeTake(take, *out);
    if (!r) {
      std::fprintf(stderr, "%s\n", r.error().text().c_str());
      return 1;
    }
    std::printf("%s\n", app::takeSummary(take, r.value()).c_str());
    return 0;
  }
  anim::WallClock clock;
  app::WindowJob job;
  job.title = "toonface play " + std::filesystem::path(*file).filename().string();
  job.duration = duration;
  if (base::Status s = app::playInWindow(*scene, sampler, clock, job); !s) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), s.error().text().c_str());
    return 1;
  }
  return 0;
}

}  // namespace

const Command& playCommand() {
  static const Command c{"play", "play a .fap, .anim or .expr file in a window or to video", kHelp,
                         run};
  return c;
}

}  // namespace toon::cli
