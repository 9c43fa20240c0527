// SPDX-License-Identifier: GPL-3.0-or-later
#include "data_dir.h"

#include <cstdlib>
#include <filesystem>

namespace toon::cli {

std::string dataDir() {
  if (const char* env = std::getenv("TOONFACE_DATA"); env != nullptr && *env != '\0') return env;
  return TOON_SOURCE_DIR;
}

std::vector<std::string> bundledFacePaths() {
  return {dataDir() + "/faces/models/pip.glb", dataDir() + "/faces/models/olli.glb",
          dataDir() + "/faces/models/bo.glb"};
}

std::string facePathOf(const std::string& arg) {
  std::error_code ec;
  if (arg.find('/') != std::string::npos || std::filesystem::exists(arg, ec)) return arg;
  for (const std::string& path : bundledFacePaths()) {
    if (std::filesystem::path(path).stem() == arg) return path;
  }
  return arg;
}

std::string bundledSetsPath(const std::string& face_path) {
  if (!face_path.empty()) {
    const std::string own =
        dataDir() + "/expressions/sets/" + std::filesystem::path(face_path).stem().string();
    std::error_code ec;
    if (std::filesystem::exists(own + "/visemes.expr", ec)) return own;
  }
  return dataDir() + "/expressions/sets/generic";
}

std::string bundledBotPath() {
  return dataDir() + "/engine/dialog/bots/toon";
}

}  // namespace toon::cli
