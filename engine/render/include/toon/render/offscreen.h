// An OpenGL 3.3 core context without a display: EGL on Mesa (surfaceless), so pictures render on
// machines with no screen and no GPU. The only code that includes EGL.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>

#include "toon/base/result.h"

namespace toon::render {

class OffscreenContext {
 public:
  // Makes a context current on this thread; fails saying why (no EGL, no GL 3.3).
  static base::Result<std::unique_ptr<OffscreenContext>> create();
  // Starts EGL's initialisation — loading Mesa and LLVM, about a tenth of a second — on a thread of
  // its own, for a command with other work to do before it draws (speech, a face to load); the
  // next create() waits for it. Where nothing is drawn after all, waitForWarmUp() must be called
  // before the process exits.
  static void warmUp();
  // Waits for warmUp's thread, if one runs: a process that exits while it is still inside EGL's
  // initialisation tears Mesa and LLVM down under it (a crash at exit, seen as a double free).
  static void waitForWarmUp();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (…)".
  std::string description() const;

 private:
  OffscreenContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace toon::render
