// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/player.h"

#include <cmath>

#include "toon/face/deform.h"
#include "toon/render/offscreen.h"
#include "toon/render/video.h"
#include "toon/render/window.h"

namespace toon::app {

fap::Stream sampledStream(const Sampler& sample, double duration, double fps) {
  fap::Stream stream;
  stream.fps = fps;
  const auto frames = static_cast<int64_t>(std::llround(duration * fps));
  for (int64_t k = 0; k < frames; ++k)
    stream.frames.push_back(sample(static_cast<double>(k) / fps));
  return stream;
}

base::Result<OfflineResult> renderOffline(const Scene& scene, const Sampler& sample,
                                          const OfflineJob& job) {
  if (!(job.fps > 0) || !(job.duration >= 0) || !std::isfinite(job.duration)) {
    return base::Error{job.out, 0, 0, "needs a finite duration and a positive frame rate"};
  }
  // The sink first: ffmpeg starts up while the GL context and the renderer do. The sound goes to
  // it as a WAV, which the sink places (a video's in its private temporary folder, removed with
  // it). Frames are read back raw and finished on the sink's thread while the next is drawn.
  render::VideoFormat format{job.render.width, job.render.height, job.fps, {}, {}};
  if (job.sound != nullptr) {
    format.write_audio = [&](const std::string& wav) { return audio::writeWav(wav, *job.sound); };
  }
  render::AntiAliasing aa = job.render.antialiasing;  // the renderer's, once it is made
  std::vector<uint8_t> scratch;
  format.prepare = [&job, &aa, &scratch](std::vector<uint8_t>& frame) {
    render::finishPicture(frame, job.render.width, job.render.height, aa, scratch);
  };
  auto sink = render::FrameSink::open(job.out, format, job.out_kind);
  if (!sink) return sink.error();
  // (a thread cannot have a GLX and an EGL context current at once under libglvnd, so a window's
  // own context serves when there is one)
  std::unique_ptr<render::OffscreenContext> offscreen;
  if (!job.current_context) {
    auto context = render::OffscreenContext::create();
    if (!context) return context.error();
    offscreen = std::move(context.value());
  }
  auto renderer = render::Renderer::create(scene.face, scene.rig, job.render);
  if (!renderer) return renderer.error();
  aa = renderer.value()->antialiasing();
  const auto frames = static_cast<int64_t>(std::llround(job.duration * job.fps));
  face::Pose pose = face::restPose(scene.rig);
  std::vector<uint8_t> rgb;
  render::Progress progress(job.label + " " + job.out, frames);
  for (int64_t k = 0; k < frames; ++k) {
    face::deform(scene.rig, sample(static_cast<double>(k) / job.fps), pose);
    renderer.value()->draw(pose);
    renderer.value()->readRaw(rgb);
    if (base::Status s = sink.value()->write(rgb); !s) return s.error();
    progress.update(k + 1);
  }
  progress.finish();
  auto path = sink.value()->finish();
  if (!path) return path.error();
  return OfflineResult{path.value(), frames};
}

base::Status playInWindow(const Scene& scene, const Sampler& sample, const anim::Clock& clock,
                          const WindowJob& job) {
  auto window = render::Window::create(job.title, job.width, job.height);
  if (!window) return window.error();
  render::RenderOptions options;
  options.width = window.value()->width();
  options.height = window.value()->height();
  auto renderer = render::Renderer::create(scene.face, scene.rig, options);
  if (!renderer) return renderer.error();
  face::Pose pose = face::restPose(scene.rig);
  while (window.value()->isOpen()) {
    const double t = clock.now();
    if (t > job.duration) break;
    window.value()->poll();
    face::deform(scene.rig, sample(t), pose);
    renderer.value()->draw(pose);
    window.value()->show(*renderer.value());
    if (job.each_frame) job.each_frame();
  }
  return base::Ok{};
}

bool windowAvailable() {
  return render::displayAvailable();
}

}  // namespace toon::app
