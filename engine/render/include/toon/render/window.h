// A GLFW window with an OpenGL 3.3 core context: resizable; the left mouse button orbits the face,
// the wheel zooms, Ctrl+R resets the view, Esc or the close button ends. GLFW is included by
// render alone: here and by the ImGui backend (ui_backend.cpp) that draws into this window.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "toon/base/result.h"
#include "toon/render/renderer.h"

namespace toon::render {

// Whether a window can be opened here: a display ($DISPLAY or $WAYLAND_DISPLAY) is named.
bool displayAvailable();

// A non-owning reference to something callable with no arguments, for a call that runs it during
// the call only: unlike std::function, making one allocates nothing (show() runs every frame).
class FrameCallback {
 public:
  FrameCallback() = default;
  template <class F>
  requires(!std::is_same_v<std::remove_cvref_t<F>, FrameCallback> && std::is_invocable_v<F&>)
      FrameCallback(F&& f)  // NOLINT: implicit by design, like std::function
      : object_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* o) { (*static_cast<std::remove_reference_t<F>*>(o))(); }) {}
  void operator()() const {
    if (call_ != nullptr) call_(object_);
  }
  explicit operator bool() const { return call_ != nullptr; }

 private:
  void* object_ = nullptr;
  void (*call_)(void*) = nullptr;
};

class Window {
 public:
  // Opens a window of width × height screen pixels and makes its context current on this thread;
  // fails saying why (no display, no GL 3.3).
  static base::Result<std::unique_ptr<Window>> create(const std::string& title, int width,
                                                      int height);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // False once the user closed the window or pressed Esc.
  bool isOpen() const;
  void close();
  // Takes back a close the user asked for (to ask about unsaved work first).
  void cancelClose();

  // Handles pending input; `wait_s` > 0 sleeps until input arrives or that many seconds pass.
  void poll(double wait_s = 0.0);

  // Shows the renderer's last drawing and whatever `overlay` draws over it, then swaps buffers;
  // afterwards resizes the renderer to the window's framebuffer (so the next draw matches the
  // window) and moves its camera to the user's view.
  // `left` pixels at the window's left are left to the overlay (a side panel): the face fills the
  // rest.
  // (`overlay` is only called during show: a lambda passed straight in is fine.)
  void show(Renderer& renderer, FrameCallback overlay = {}, int left = 0);

  // The next show() also saves what the window shows (face and overlay) as PNG at `path`; the
  // result of the last such save.
  void requestScreenshot(std::string path) { screenshot_path_ = std::move(path); }
  const base::Status& lastScreenshot() const { return screenshot_status_; }

  // The framebuffer's size in pixels.
  int width() const;
  int height() const;

  // The camera as the user has orbited and zoomed it.
  const View& view() const { return view_; }

  // While true, the mouse does not move the view (a UI layer over the face has it).
  void blockMouse(bool blocked) { mouse_blocked_ = blocked; }

  // The GLFW window, for a UI layer (Dear ImGui) that draws into it.
  void* handle() const { return window_; }

 private:
  Window() = default;
  void* window_ = nullptr;
  View view_;
  bool dragging_ = false;
  bool mouse_blocked_ = false;
  std::string screenshot_path_;
  base::Status screenshot_status_ = base::Ok{};
  double last_x_ = 0, last_y_ = 0;
  friend struct WindowCallbacks;
};

}  // namespace toon::render
