// Where the bundled data (faces/models/, engine/dialog/bots/) is found at run time.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "toon/base/result.h"
#include "toon/face/face_fit.h"

namespace toon::cli {

// The folder holding faces/models/: $TOONFACE_DATA if set, else the source tree the binary was
// built from.
std::string dataDir();

// The bundled faces, pip first.
std::vector<std::string> bundledFacePaths();

// What a --face argument names: a bundled face by its name ("pip", "olli", "bo") unless a file of
// that name is there, else the path as given.
std::string facePathOf(const std::string& arg);

// The viseme and emotion FAP sets (visemes.expr, emotions.expr) for a face: those retargeted onto
// it from the PDE templates (expressions/sets/NAME for NAME.glb) where they exist, else the
// hand-made generic ones.
std::string bundledSetsPath(const std::string& face_path = "");

// The point layout `face fit` proposes from: the bundled faces' but `except` (a path; "" for
// none).
base::Result<face::PointTemplate> bundledPointTemplate(const std::string& except = "");

// The bundled bot's folder.
std::string bundledBotPath();

}  // namespace toon::cli
