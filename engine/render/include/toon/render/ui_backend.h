// Dear ImGui's platform and renderer backends (GLFW + OpenGL 3) on a window: the backend half of
// the split ImGui itself makes. The widgets — the chat's overlay, the editor's panels — live in
// engine/app, which draws them between beginFrame() and endFrame().
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "toon/base/result.h"
#include "toon/render/window.h"

namespace toon::render {

class UiBackend {
 public:
  // Sets Dear ImGui up on the window (a context, its GLFW and OpenGL 3 backends).
  static base::Result<std::unique_ptr<UiBackend>> create(Window& window);
  ~UiBackend();
  UiBackend(const UiBackend&) = delete;
  UiBackend& operator=(const UiBackend&) = delete;

  // Begins one UI frame (widgets may be drawn until endFrame), and ends it: renders the widgets
  // into the window's current frame.
  void beginFrame();
  void endFrame();

  // Whether the UI has the mouse this frame (the view should not move then).
  bool wantsInput() const;

 private:
  UiBackend() = default;
};

}  // namespace toon::render
