// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/render/offscreen.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <future>
#include <mutex>

namespace toon::render {
namespace {

// The surfaceless display (the same handle for every call: EGL keeps one per platform and native
// display), initialised; EGL_NO_DISPLAY where there is none.
EGLDisplay initialisedDisplay() {
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay display = EGL_NO_DISPLAY;
  if (get_platform_display != nullptr) {
    display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  }
  if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) return EGL_NO_DISPLAY;
  return display;
}

// warmUp's work, waited for (and its result dropped) before create() calls EGL itself.
std::mutex warm_mutex;
std::future<void> warming;

}  // namespace

void OffscreenContext::warmUp() {
  std::lock_guard<std::mutex> lock(warm_mutex);
  if (!warming.valid()) warming = std::async(std::launch::async, [] { initialisedDisplay(); });
}

void OffscreenContext::waitForWarmUp() {
  std::lock_guard<std::mutex> lock(warm_mutex);
  if (warming.valid()) warming.wait();
}

base::Result<std::unique_ptr<OffscreenContext>> OffscreenContext::create() {
  {
    std::lock_guard<std::mutex> lock(warm_mutex);
    if (warming.valid()) warming.get();
  }
  EGLDisplay display = initialisedDisplay();
  if (display == EGL_NO_DISPLAY) {
    return base::plainError("no EGL display (install Mesa: libegl-mesa0, libgl1-mesa-dri)");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) return base::plainError("EGL has no desktop OpenGL");
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  eglChooseConfig(display, config_attributes, &config, 1, &count);
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, count > 0 ? config : EGL_NO_CONFIG_KHR,
                                        EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    return base::plainError("EGL could not make an OpenGL 3.3 core context");
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    return base::plainError("EGL could not make the context current without a surface");
  }
  std::unique_ptr<OffscreenContext> c(new OffscreenContext());
  c->display_ = display;
  c->context_ = context;
  return c;
}

OffscreenContext::~OffscreenContext() {
  auto display = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
  eglTerminate(display);
}

std::string OffscreenContext::description() const {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string("OpenGL ") + (version ? version : "?") + ", " + (renderer ? renderer : "?");
}

}  // namespace toon::render
