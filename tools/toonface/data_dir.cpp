// SPDX-License-Identifier: GPL-3.0-or-later
#include "data_dir.h"

#include <cstdlib>
#include <filesystem>

#include "toon/face/gltf_io.h"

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

base::Result<face::PointTemplate> bundledPointTemplate(const std::string& except) {
  std::vector<face::Face> faces;
  for (const std::string& p : bundledFacePaths()) {
    if (p == except) continue;
    auto f = face::loadFace(p);
    if (!f) return f.error();
    faces.push_back(std::move(f.value()));
  }
  std::vector<const face::Face*> ptrs;
  for (const face::Face& f : faces)
    ptrs.push_back(&f);
  return face::pointTemplate(ptrs);
}

std::string bundledBotPath() {
  return dataDir() + "/engine/dialog/bots/toon";
}

}  // namespace toon::cli
