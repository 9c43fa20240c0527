// What glTF reading (gltf_read.cpp) and writing (gltf_write.cpp) share: the one choice of .glb or
// .gltf by a path's extension.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "toon/base/result.h"

namespace toon::face {

// Whether `path` names a binary glTF file (.glb) rather than glTF JSON (.gltf), by its extension
// (all lower or all upper case); any other name is an error naming the two.
inline base::Result<bool> isBinaryGltf(const std::string& path) {
  if (path.ends_with(".glb") || path.ends_with(".GLB")) return true;
  if (path.ends_with(".gltf") || path.ends_with(".GLTF")) return false;
  return base::Error{path, 0, 0, "unknown format: expected a .glb or .gltf file"};
}

}  // namespace toon::face
