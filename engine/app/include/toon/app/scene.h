// A face ready to animate: the glTF face, its rig and the viseme and emotion FAP sets.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "toon/base/result.h"
#include "toon/face/face.h"
#include "toon/face/rig.h"
#include "toon/fap/expression_sets.h"

namespace toon::app {

struct Scene {
  face::Face face;
  face::Rig rig;
  fap::ExpressionSets sets;
};

// Loads the face at `face_path` (.glb/.gltf), binds its rig and reads the sets in `sets_folder`.
base::Result<Scene> loadScene(const std::string& face_path, const std::string& sets_folder);

}  // namespace toon::app
