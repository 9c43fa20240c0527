// The cartoon look: a deformed face drawn with cel shading (tone bands) and silhouette outlines of
// constant screen width, eyes whose iris and pupil are round discs drawn by angle from the eye's
// axis (no facets at any size), multisampled into an offscreen framebuffer and resolved, read
// back as RGB. Needs a current GL 3.3 core context.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "toon/base/result.h"
#include "toon/face/deform.h"
#include "toon/face/face.h"
#include "toon/face/rig.h"

namespace toon::render {

// How edges are smoothed. post (what every output uses): the finished picture filtered (FXAA's
// algorithm, on the CPU) as it is read back or shown — on llvmpipe a small part of what
// multisampling costs; msaa: `samples` per pixel, resolved before readback and display.
enum class AntiAliasing { none, post, msaa };

struct RenderOptions {
  int width = 640;
  int height = 480;
  glm::vec3 background{0.93f, 0.95f, 0.98f};  // linear RGB
  float outline = 2.2f;  // outline width in pixels of a 480-pixel-high picture, scaled with the
                         // height: the same on screen at any distance and zoom (0: none)
  int bands = 3;         // tone bands of the cel shading
  AntiAliasing antialiasing = AntiAliasing::post;
  int samples = 4;   // per pixel, for AntiAliasing::msaa
  float yaw = 0.0f;  // camera turned about the face's vertical axis, rad
};

// Where the camera looks from, relative to the framing of the face's bounds.
struct View {
  float yaw = 0.0f;    // turned about the face's vertical axis, rad (positive: from its left)
  float pitch = 0.0f;  // raised above the face's horizontal plane, rad
  float zoom = 1.0f;   // > 1 comes closer
};

// What turns readRaw's picture into readPixels': the post pass where `aa` asks for it, then the
// rows turned top first, in place. `scratch` is the filter's (reused: one per thread).
void finishPicture(std::vector<uint8_t>& picture, int width, int height, AntiAliasing aa,
                   std::vector<uint8_t>& scratch);

class Renderer {
 public:
  // Uploads the face's meshes and builds the shaders; the camera frames the face's bounds.
  static base::Result<std::unique_ptr<Renderer>> create(const face::Face& face,
                                                        const face::Rig& rig,
                                                        const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws a pose (from face::deform, rig vertex order) into the framebuffer.
  void draw(const face::Pose& pose);

  // The framebuffer as width × height × 3 bytes, top row first.
  std::vector<uint8_t> pixels() const;
  // The same into `rgb` (resized once; per-frame use allocates nothing after the first).
  void readPixels(std::vector<uint8_t>& rgb) const;
  // The framebuffer as GL holds it, bottom row first and not yet through the post pass: for a
  // caller that finishes it elsewhere with finishPicture (a video's sink, on its own thread, while
  // the next frame is drawn). readPixels is readRaw and finishPicture.
  void readRaw(std::vector<uint8_t>& raw) const;

  // Copies the last drawing to the current context's default framebuffer (a window), scaled to
  // width × height pixels, `left` pixels from its left edge.
  void present(int left, int width, int height) const;

  // Waits until the GL has finished drawing (benchmarks split draw from readback with it).
  void finish() const;

  // Where a face-space point appears in the image, in pixels from the top left (and whether it is
  // in front of the camera).
  glm::vec2 project(const glm::vec3& point, bool* visible = nullptr) const;

  // Moves the camera; the next draw uses it.
  void setView(const View& view);
  // Changes the image size (a resized window); the next draw uses it.
  void resize(int width, int height);

  const RenderOptions& options() const { return options_; }
  // The anti-aliasing it draws with: the options' (post where MSAA was asked for and the GL has
  // none).
  AntiAliasing antialiasing() const;

  struct Gl;

 private:
  Renderer() = default;
  RenderOptions options_;
  View view_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace toon::render
