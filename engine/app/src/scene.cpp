// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/scene.h"

#include "toon/face/gltf_io.h"

namespace toon::app {

base::Result<Scene> loadScene(const std::string& face_path, const std::string& sets_folder) {
  Scene scene;
  auto face = face::loadFace(face_path);
  if (!face) return face.error();
  scene.face = std::move(face.value());
  auto rig = face::buildRig(scene.face);
  if (!rig) return rig.error();
  scene.rig = std::move(rig.value());
  auto sets = fap::readExpressionSets(sets_folder);
  if (!sets) return sets.error();
  scene.sets = sets.value();
  return scene;
}

}  // namespace toon::app
