// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/render/window.h"

#include <epoxy/gl.h>
// GLFW after the GL loader, and without its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "toon/render/image.h"

namespace toon::render {

namespace {
std::string g_glfw_error;
void onError(int /*code*/, const char* text) {
  g_glfw_error = text;
}
}  // namespace

struct WindowCallbacks {
  static Window& of(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }
  static void button(GLFWwindow* w, int button, int action, int /*mods*/) {
    Window& self = of(w);
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    self.dragging_ = action == GLFW_PRESS && !self.mouse_blocked_;
    glfwGetCursorPos(w, &self.last_x_, &self.last_y_);
  }
  static void cursor(GLFWwindow* w, double x, double y) {
    Window& self = of(w);
    if (!self.dragging_) return;
    self.view_.yaw -= static_cast<float>(x - self.last_x_) * 0.008f;
    self.view_.pitch =
        std::clamp(self.view_.pitch + static_cast<float>(y - self.last_y_) * 0.008f, -1.3f, 1.3f);
    self.last_x_ = x;
    self.last_y_ = y;
  }
  static void scroll(GLFWwindow* w, double /*dx*/, double dy) {
    Window& self = of(w);
    if (self.mouse_blocked_) return;
    self.view_.zoom = std::clamp(self.view_.zoom * (dy > 0 ? 1.1f : 1.0f / 1.1f), 0.3f, 6.0f);
  }
  static void key(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
    if (action != GLFW_PRESS) return;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
    // R resets the view, unless a text field has the keyboard (the chat line types with it).
    if (key == GLFW_KEY_R && (mods & GLFW_MOD_CONTROL) != 0) of(w).view_ = View{};
  }
};

bool displayAvailable() {
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  return (x != nullptr && *x != '\0') || (wl != nullptr && *wl != '\0');
}

base::Result<std::unique_ptr<Window>> Window::create(const std::string& title, int width,
                                                     int height) {
  if (!displayAvailable()) {
    return base::plainError("no display (DISPLAY is not set); run headless or under xvfb-run");
  }
  glfwSetErrorCallback(onError);
  if (glfwInit() != GLFW_TRUE) return base::plainError("GLFW: " + g_glfw_error);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (w == nullptr) {
    glfwTerminate();
    return base::plainError("GLFW could not open an OpenGL 3.3 window: " + g_glfw_error);
  }
  glfwMakeContextCurrent(w);
  glfwSwapInterval(1);
  std::unique_ptr<Window> self(new Window());
  self->window_ = w;
  glfwSetWindowUserPointer(w, self.get());
  glfwSetMouseButtonCallback(w, WindowCallbacks::button);
  glfwSetCursorPosCallback(w, WindowCallbacks::cursor);
  glfwSetScrollCallback(w, WindowCallbacks::scroll);
  glfwSetKeyCallback(w, WindowCallbacks::key);
  return self;
}

Window::~Window() {
  glfwDestroyWindow(static_cast<GLFWwindow*>(window_));
  glfwTerminate();
}

bool Window::isOpen() const {
  return glfwWindowShouldClose(static_cast<GLFWwindow*>(window_)) == GLFW_FALSE;
}

void Window::close() {
  glfwSetWindowShouldClose(static_cast<GLFWwindow*>(window_), GLFW_TRUE);
}

void Window::cancelClose() {
  glfwSetWindowShouldClose(static_cast<GLFWwindow*>(window_), GLFW_FALSE);
}

void Window::poll(double wait_s) {
  if (wait_s > 0) {
    glfwWaitEventsTimeout(wait_s);
  } else {
    glfwPollEvents();
  }
}

int Window::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(static_cast<GLFWwindow*>(window_), &w, &h);
  return w;
}

int Window::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(static_cast<GLFWwindow*>(window_), &w, &h);
  return h;
}

void Window::show(Renderer& renderer, FrameCallback overlay, int left) {
  const int w = std::max(width(), 1), h = std::max(height(), 1);
  left = std::clamp(left, 0, w - 1);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
  glClearColor(0.93f, 0.95f, 0.98f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  renderer.present(left, w - left, h);
  if (overlay) {
    glViewport(0, 0, w, h);
    overlay();
  }
  if (!screenshot_path_.empty()) {
    std::vector<uint8_t> rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    std::vector<uint8_t> flipped(rgb.size());
    const size_t row = static_cast<size_t>(w) * 3;
    for (int y = 0; y < h; ++y)
      std::copy_n(rgb.begin() + static_cast<ptrdiff_t>(static_cast<size_t>(h - 1 - y) * row), row,
                  flipped.begin() + static_cast<ptrdiff_t>(static_cast<size_t>(y) * row));
    screenshot_status_ = writeImage(screenshot_path_, Image{w, h, std::move(flipped)});
    screenshot_path_.clear();
  }
  glfwSwapBuffers(static_cast<GLFWwindow*>(window_));
  renderer.resize(w - left, h);
  renderer.setView(view_);
}

}  // namespace toon::render
