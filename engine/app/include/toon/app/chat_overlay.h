// The chat window's overlay, Dear ImGui widgets over the face: the last turns, the reply as a
// subtitle, a status line and the input line. (The backends are render::UiBackend's.)
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace toon::app {

struct OverlayState {
  std::string subtitle;                                      // the reply being spoken
  std::vector<std::pair<std::string, std::string>> history;  // (you, bot), oldest first
  std::string status;                                        // one line at the top
  std::string bot_name = "bot";
};

class ChatOverlay {
 public:
  // Draws the overlay's widgets into the current UI frame (between the backend's beginFrame and
  // endFrame); returns the line the user entered, if they pressed Enter on one this frame.
  std::optional<std::string> draw(const OverlayState& state);

 private:
  std::string input_;
  bool focus_ = true;
};

}  // namespace toon::app
