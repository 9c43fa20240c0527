// The editor in a window: the face beside Dear ImGui panels for the FAP, face and animation
// editors; with a script, the script's commands run one a frame (docs/editor.md).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "toon/app/editor.h"
#include "toon/base/result.h"

namespace toon::app {

// Runs the editor until the user quits, or the script ends (with or without its quit); fails where
// the window could not open or a script command (a screenshot included) failed.
base::Status editInWindow(Editor& editor, const std::string& script_path = "");

}  // namespace toon::app
