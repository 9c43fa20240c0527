// Pictures of a scene, offscreen: one frame, a labelled contact sheet of the face's visemes and
// expressions. What `toonface shot` and `sheet` write, and what tests and the README pictures use.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "toon/app/scene.h"
#include "toon/base/result.h"
#include "toon/face/rig.h"
#include "toon/fap/frame.h"
#include "toon/render/image.h"
#include "toon/render/offscreen.h"
#include "toon/render/renderer.h"

namespace toon::app {

// An offscreen GL context and a renderer for one scene; owns both. The scene must outlive it.
class Camera {
 public:
  // Opens EGL and builds the renderer (options: size, background, yaw); fails without EGL.
  static base::Result<Camera> open(const Scene& scene, const render::RenderOptions& options);

  // The scene showing `frame` (68 FAP values in FAPU): width × height RGB.
  render::Image shoot(const fap::Frame& frame);
  // The scene in an already deformed pose (sized for the scene's rig).
  render::Image shoot(const face::Pose& pose);

  const render::RenderOptions& options() const { return renderer_->options(); }

 private:
  Camera() = default;
  const Scene* scene_ = nullptr;
  std::unique_ptr<render::OffscreenContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  face::Pose pose_;
};

// A labelled contact sheet of pictures, `columns` cells a row, on the camera's background colour.
render::Image sheetOf(const Camera& camera, const std::vector<render::Image>& cells,
                      const std::vector<std::string>& labels, int columns);

// The contact sheet `toonface sheet` writes: neutral, the 15 visemes and the 6 expressions of the
// scene's sets, labelled, six cells a row, on the camera's background colour.
render::Image visemeSheet(Camera& camera, const Scene& scene);

}  // namespace toon::app
