// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/camera.h"

#include <cmath>
#include <string>
#include <vector>

#include "toon/face/deform.h"
#include "toon/fap/expression.h"
#include "toon/fap/viseme.h"

namespace toon::app {

base::Result<Camera> Camera::open(const Scene& scene, const render::RenderOptions& options) {
  Camera camera;
  auto context = render::OffscreenContext::create();
  if (!context) return context.error();
  camera.context_ = std::move(context.value());
  auto renderer = render::Renderer::create(scene.face, scene.rig, options);
  if (!renderer) return renderer.error();
  camera.renderer_ = std::move(renderer.value());
  camera.scene_ = &scene;
  camera.pose_ = face::restPose(scene.rig);
  return camera;
}

render::Image Camera::shoot(const fap::Frame& frame) {
  face::deform(scene_->rig, frame, pose_);
  return shoot(pose_);
}

render::Image Camera::shoot(const face::Pose& pose) {
  renderer_->draw(pose);
  render::Image image{renderer_->options().width, renderer_->options().height, {}};
  renderer_->readPixels(image.rgb);
  return image;
}

render::Image sheetOf(const Camera& camera, const std::vector<render::Image>& cells,
                      const std::vector<std::string>& labels, int columns) {
  const glm::vec3 bg = camera.options().background;
  const uint8_t paper[3] = {static_cast<uint8_t>(std::lround(bg.r * 255.0f)),
                            static_cast<uint8_t>(std::lround(bg.g * 255.0f)),
                            static_cast<uint8_t>(std::lround(bg.b * 255.0f))};
  return render::contactSheet(cells, labels, columns, paper);
}

render::Image visemeSheet(Camera& camera, const Scene& scene) {
  std::vector<render::Image> cells;
  std::vector<std::string> labels;
  cells.push_back(camera.shoot(fap::Frame{}));
  labels.emplace_back("neutral");
  for (const fap::VisemeInfo& v : fap::visemeTable()) {
    const auto i = static_cast<size_t>(v.viseme);
    cells.push_back(camera.shoot(scene.sets.visemes[i]));
    labels.push_back(std::to_string(i) + " " + std::string(v.name));
  }
  for (const fap::ExpressionInfo& e : fap::expressionTable()) {
    const auto i = static_cast<size_t>(e.expression);
    if (i == 0) continue;
    cells.push_back(camera.shoot(scene.sets.emotions[i]));
    labels.emplace_back(e.name);
  }
  return sheetOf(camera, cells, labels, 6);
}

}  // namespace toon::app
