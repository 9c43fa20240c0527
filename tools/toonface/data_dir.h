// Where the bundled data (faces/models/, engine/dialog/bots/) is found at run time.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

namespace toon::cli {

// The folder holding faces/models/: $TOONFACE_DATA if set, else the source tree the binary was
// built from.
std::string dataDir();

// The bundled faces, pip first.
std::vector<std::string> bundledFacePaths();

// The bundled viseme and emotion FAP sets (visemes.expr, emotions.expr).
std::string bundledSetsPath();

// The bundled bot's folder.
std::string bundledBotPath();

}  // namespace toon::cli
