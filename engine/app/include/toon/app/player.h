// Showing an animation: rendered offline to a video or PNG frames, or live in a window against a
// clock. Both take a sampler, the frame the face shows at a time (usually anim::frameAt).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <limits>
#include <string>

#include "toon/anim/clock.h"
#include "toon/app/scene.h"
#include "toon/audio/wav.h"
#include "toon/base/result.h"
#include "toon/fap/frame.h"
#include "toon/fap/stream.h"
#include "toon/render/renderer.h"
#include "toon/render/video.h"

namespace toon::app {

using Sampler = std::function<fap::Frame(double seconds)>;

// The frames a sampler gives at k / fps for round(duration × fps) frames, as a FAP stream.
fap::Stream sampledStream(const Sampler& sample, double duration, double fps);

struct OfflineJob {
  double duration = 1.0;  // seconds
  double fps = 25.0;      // frames per second: round(duration × fps) frames, k at k / fps
  std::string out;        // x.mp4 (ffmpeg) or a folder of PNG frames, as out_kind says
  render::SinkKind out_kind = render::SinkKind::video;
  const audio::Pcm* sound = nullptr;  // muxed into the video, or written beside the frames
  render::RenderOptions render;       // size, background
  std::string label = "render";       // the progress bar's
  bool current_context = false;       // draw in the GL context current on this thread (a window's)
                                      // instead of making an offscreen EGL one
};

struct OfflineResult {
  std::string path;  // what was written
  int64_t frames = 0;
};

// Renders the job offscreen (EGL) frame by frame into its output.
base::Result<OfflineResult> renderOffline(const Scene& scene, const Sampler& sample,
                                          const OfflineJob& job);

// Whether there is a display to open a window on (DISPLAY or WAYLAND_DISPLAY set); without one,
// the commands work headless.
bool windowAvailable();

struct WindowJob {
  std::string title = "toonface";
  int width = 800, height = 600;
  double duration = std::numeric_limits<double>::infinity();  // seconds; then the window closes
  std::function<void()> each_frame;  // where set, called once a frame (e.g. to pass on a notice)
};

// Plays in a GLFW window, sampling at the clock's time each displayed frame, until the window is
// closed or the clock passes the duration. Fails where no window can be opened.
base::Status playInWindow(const Scene& scene, const Sampler& sample, const anim::Clock& clock,
                          const WindowJob& job);

}  // namespace toon::app
