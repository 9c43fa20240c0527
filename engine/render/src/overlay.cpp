// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/render/overlay.h"

#include <imgui.h>
#include <imgui_stdlib.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

namespace toon::render {

fap::Result<std::unique_ptr<Overlay>> Overlay::create(Window& window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // nothing written beside the user's files
  ImGui::StyleColorsLight();
  ImGui::GetStyle().WindowRounding = 6.0f;
  if (!ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(window.handle()), true) ||
      !ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext();
    return fap::Error{"", 0, 0, "Dear ImGui could not start on the window"};
  }
  return std::unique_ptr<Overlay>(new Overlay());
}

Overlay::~Overlay() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool Overlay::wantsInput() const {
  const ImGuiIO& io = ImGui::GetIO();
  return io.WantCaptureMouse;
}

void Overlay::beginFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Overlay::endFrame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

std::optional<std::string> Overlay::draw(const OverlayState& state) {
  beginFrame();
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
  endFrame();
  return entered;
}

}  // namespace toon::render
