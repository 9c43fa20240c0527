// The chat window's overlay, drawn with Dear ImGui over the face: the last turns, the reply as a
// subtitle, a status line and the input line. The only code that includes Dear ImGui.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "toon/fap/result.h"
#include "toon/render/window.h"

namespace toon::render {

struct OverlayState {
  std::string subtitle;                                      // the reply being spoken
  std::vector<std::pair<std::string, std::string>> history;  // (you, bot), oldest first
  std::string status;                                        // one line at the top
  std::string bot_name = "bot";
};

class Overlay {
 public:
  // Sets Dear ImGui up on the window (its GLFW and OpenGL 3 backends).
  static fap::Result<std::unique_ptr<Overlay>> create(Window& window);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // Draws the overlay into the window's current frame; returns the line the user entered, if
  // they pressed Enter on a line this frame.
  std::optional<std::string> draw(const OverlayState& state);

  // For other panels built with Dear ImGui's widgets: begins and ends (renders) one UI frame.
  void beginFrame();
  void endFrame();

  // Whether the overlay has the keyboard or the mouse (the view should not move then).
  bool wantsInput() const;

 private:
  Overlay() = default;
  std::string input_;
  bool focus_ = true;
};

}  // namespace toon::render
