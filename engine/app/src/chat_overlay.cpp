// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/chat_overlay.h"

#include <imgui.h>
#include <imgui_stdlib.h>

namespace toon::app {

std::optional<std::string> ChatOverlay::draw(const OverlayState& state) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float w = vp->Size.x, h = vp->Size.y;
  const ImGuiWindowFlags bare = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                ImGuiWindowFlags_NoSavedSettings |
                                ImGuiWindowFlags_NoFocusOnAppearing;
  // The status line and the last turns, top left.
  ImGui::SetNextWindowPos(ImVec2(8, 8));
  ImGui::SetNextWindowSize(ImVec2(w * 0.42f, 0));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("history", nullptr, bare | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextDisabled("%s", state.status.c_str());
  const size_t from = state.history.size() > 4 ? state.history.size() - 4 : 0;
  for (size_t i = from; i < state.history.size(); ++i) {
    ImGui::TextWrapped("you: %s", state.history[i].first.c_str());
    ImGui::TextWrapped("%s: %s", state.bot_name.c_str(), state.history[i].second.c_str());
  }
  ImGui::End();
  // The subtitle, above the input line.
  if (!state.subtitle.empty()) {
    ImGui::SetNextWindowPos(ImVec2(w * 0.5f, h - 64), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(w * 0.9f, h * 0.4f));
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("subtitle", nullptr, bare | ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushTextWrapPos(w * 0.85f);
    ImGui::TextUnformatted(state.subtitle.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
  }
  // The input line along the bottom.
  std::optional<std::string> entered;
  ImGui::SetNextWindowPos(ImVec2(8, h - 48));
  ImGui::SetNextWindowSize(ImVec2(w - 16, 40));
  ImGui::Begin("input", nullptr, bare);
  ImGui::SetNextItemWidth(-1);
  if (focus_) {
    ImGui::SetKeyboardFocusHere();
    focus_ = false;
  }
  if (ImGui::InputTextWithHint("##line", "type to talk, Enter to send, Esc to quit", &input_,
                               ImGuiInputTextFlags_EnterReturnsTrue)) {
    entered = input_;
    input_.clear();
    focus_ = true;
  }
  ImGui::End();
  return entered;
}

}  // namespace toon::app
