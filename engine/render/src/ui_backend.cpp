// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/render/ui_backend.h"

#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

namespace toon::render {

base::Result<std::unique_ptr<UiBackend>> UiBackend::create(Window& window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // nothing written beside the user's files
  ImGui::StyleColorsLight();
  ImGui::GetStyle().WindowRounding = 6.0f;
  if (!ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(window.handle()), true) ||
      !ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext();
    return base::plainError("Dear ImGui could not start on the window");
  }
  return std::unique_ptr<UiBackend>(new UiBackend());
}

UiBackend::~UiBackend() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool UiBackend::wantsInput() const {
  const ImGuiIO& io = ImGui::GetIO();
  return io.WantCaptureMouse;
}

void UiBackend::beginFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void UiBackend::endFrame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace toon::render
