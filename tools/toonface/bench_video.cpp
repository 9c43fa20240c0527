// toonface bench video: a spoken sentence exported to MP4 the way `say --out x.mp4` does it, as a
// multiple of real time, beside its parts measured alone in the same run — the speech, the face's
// load, the frames drawn with nothing encoding them, and ffmpeg encoding the same frames from
// memory — so that a change shows where the time went and how much of it overlaps.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "bench.h"
#include "scene_arg.h"
#include "toon/app/take.h"
#include "toon/base/elapsed.h"
#include "toon/face/deform.h"
#include "toon/render/offscreen.h"
#include "toon/render/video.h"
#include "toon/talk/spoken.h"
#include "toon/talk/staging.h"

namespace toon::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kSentence =
    "Hello! I am Pip, and these are my friends. We talk with our faces, and the words move our "
    "mouths.";
constexpr double kFps = 25.0;  // say's

// Processor seconds of this process and of its finished children (ffmpeg) together.
double cpuSeconds() {
  auto seconds = [](const rusage& u) {
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  };
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  return seconds(self) + seconds(children);
}

}  // namespace

int benchVideo(Args& args) {
  const SceneArgs scene_args = takeSceneArgs(args);
  const std::optional<int64_t> runs_opt = args.integer("--runs", 1, 20, 3);
  if (!args.finish()) return 2;
  const int runs = static_cast<int>(*runs_opt);
  if (!render::ffmpegAvailable()) {
    std::fprintf(stderr, "%s: bench video needs ffmpeg (Debian package ffmpeg)\n",
                 args.program().c_str());
    return 1;
  }
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path() /
                       ("toonface-bench-video-" + std::to_string(static_cast<long>(getpid())));
  fs::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "%s: %s: %s\n", args.program().c_str(), dir.c_str(), ec.message().c_str());
    return 1;
  }
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } cleanup{dir};
  const std::string out = (dir / "take.mp4").string();
  auto fail = [&](const std::string& text) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), text.c_str());
    return 1;
  };

  // The export as `say` makes it: the GL driver loads while the speech is made, then the face,
  // then the frames into ffmpeg. The first run also loads the driver and espeak-ng's voice.
  talk::EspeakVoice voice(speech::VoiceOptions{});
  render::RenderOptions options;
  double speech_seconds = 0;
  int64_t frames = 0;
  std::vector<double> export_s, export_cpu, speak_s, load_s;
  double first_run = 0;
  for (int run = 0; run <= runs; ++run) {
    const double cpu0 = cpuSeconds();
    const auto start = Clock::now();
    render::OffscreenContext::warmUp();
    auto spoken = talk::speak(voice, kSentence);
    if (!spoken) return fail(spoken.error().text());
    const double t_speak = base::secondsSince(start);
    const auto loading = Clock::now();
    std::optional<app::Scene> scene = loadSceneOrSay(scene_args);
    if (!scene) return 1;
    const double t_load = base::secondsSince(loading);
    const speech::Utterance& u = spoken.value().utterance;
    const audio::Pcm sound = app::pcmOf(u);
    anim::Animator animator = talk::animatorFor(scene->sets, 1.0f);
    animator.speech = spoken.value().track;
    app::Take take;
    take.duration = u.seconds();
    take.fps = kFps;
    take.sound = &sound;
    take.render = options;
    take.label = "bench";
    take.scene = &*scene;
    take.sample = [&animator](double t) { return anim::frameAt(animator, t); };
    auto r = app::writeTake(take, out);
    if (!r) return fail(r.error().text());
    const double took = base::secondsSince(start);
    speech_seconds = u.seconds();
    frames = r.value().frames;
    if (run == 0) {
      first_run = took;
      continue;
    }
    export_s.push_back(took);
    export_cpu.push_back(cpuSeconds() - cpu0);
    speak_s.push_back(t_speak);
    load_s.push_back(t_load);
  }

  // Its parts alone: the same frames drawn and finished (filtered, turned upright) with nothing
  // encoding them, kept; then ffmpeg encoding the kept frames with the sound.
  auto spoken = talk::speak(voice, kSentence);
  if (!spoken) return fail(spoken.error().text());
  std::optional<app::Scene> scene = loadSceneOrSay(scene_args);
  if (!scene) return 1;
  anim::Animator animator = talk::animatorFor(scene->sets, 1.0f);
  animator.speech = spoken.value().track;
  const audio::Pcm sound = app::pcmOf(spoken.value().utterance);
  std::vector<std::vector<uint8_t>> kept(static_cast<size_t>(frames));
  std::vector<double> draw_s, encode_s;
  for (int run = 0; run < runs; ++run) {
    const auto start = Clock::now();
    auto context = render::OffscreenContext::create();
    if (!context) return fail(context.error().text());
    auto renderer = render::Renderer::create(scene->face, scene->rig, options);
    if (!renderer) return fail(renderer.error().text());
    face::Pose pose = face::restPose(scene->rig);
    std::vector<uint8_t> scratch;
    for (int64_t k = 0; k < frames; ++k) {
      face::deform(scene->rig, anim::frameAt(animator, static_cast<double>(k) / kFps), pose);
      renderer.value()->draw(pose);
      std::vector<uint8_t>& frame = kept[static_cast<size_t>(k)];
      renderer.value()->readRaw(frame);
      render::finishPicture(frame, options.width, options.height, renderer.value()->antialiasing(),
                            scratch);
    }
    draw_s.push_back(base::secondsSince(start));
  }
  for (int run = 0; run < runs; ++run) {
    const auto start = Clock::now();
    render::VideoFormat format{options.width, options.height, kFps, {}, {}};
    format.write_audio = [&](const std::string& wav) { return audio::writeWav(wav, sound); };
    auto sink = render::FrameSink::open(out, format, render::SinkKind::video);
    if (!sink) return fail(sink.error().text());
    for (const std::vector<uint8_t>& frame : kept) {
      if (base::Status s = sink.value()->write(frame); !s) return fail(s.error().text());
    }
    if (auto done = sink.value()->finish(); !done) return fail(done.error().text());
    encode_s.push_back(base::secondsSince(start));
  }

  const double exp = percentile(export_s, 0.5), cpu = percentile(export_cpu, 0.5);
  const double speak = percentile(speak_s, 0.5), load = percentile(load_s, 0.5);
  const double draw = percentile(draw_s, 0.5), encode = percentile(encode_s, 0.5);
  const double parts = speak + load + draw + encode;
  BenchReport report("video");
  report.line("bench video: %s, %.2f s of speech, %lld frames at %dx%d, median of %d runs\n",
              fs::path(scene_args.face).stem().c_str(), speech_seconds,
              static_cast<long long>(frames), options.width, options.height, runs);
  report.line("  %-44s %7.2f s  %5.2fx real time, %.2f processor s (%.2f cores)\n",
              "export (say --out x.mp4, in this process)", exp, speech_seconds / exp, cpu,
              cpu / exp);
  report.line("  %-44s %7.2f s  (the GL driver and the voice loading too)\n", "its first run",
              first_run);
  report.line("  its parts alone:\n");
  report.line("  %-44s %7.0f ms\n", "  speech synthesis", 1000 * speak);
  report.line("  %-44s %7.0f ms\n", "  loading the face", 1000 * load);
  report.line("  %-44s %7.2f s  %5.1f ms a frame\n", "  drawing (GL start, frames drawn, finished)",
              draw, 1000 * draw / static_cast<double>(frames));
  report.line("  %-44s %7.2f s  %5.1f ms a frame\n", "  encoding (ffmpeg, the frames from memory)",
              encode, 1000 * encode / static_cast<double>(frames));
  report.line("  the parts add up to %.2f s: the export takes %.2fx their sum\n", parts,
              exp / parts);
  report.figure("export_x_real_time", speech_seconds / exp);
  report.figure("export_s", exp);
  report.figure("export_cores", cpu / exp);
  report.figure("first_run_s", first_run);
  report.figure("speech_ms", 1000 * speak);
  report.figure("face_load_ms", 1000 * load);
  report.figure("draw_ms_per_frame", 1000 * draw / static_cast<double>(frames));
  report.figure("encode_ms_per_frame", 1000 * encode / static_cast<double>(frames));
  report.figure("export_vs_parts", exp / parts);
  return 0;
}

}  // namespace toon::cli
