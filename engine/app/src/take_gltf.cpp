// SPDX-License-Identifier: GPL-3.0-or-later
// A take as an animated glTF face.
#include "take_writers.h"
#include "toon/base/atomic_file.h"
#include "toon/face/gltf_io.h"
#include "toon/face/morph_targets.h"

namespace toon::app {

base::Result<std::string> takeGlbBytes(const Take& take, int64_t& frames) {
  if (take.scene == nullptr) return base::plainError("this take has no face to write");
  if (!(take.fps > 0) || !(take.duration >= 0)) {
    return base::plainError("needs a finite duration and a positive frame rate");
  }
  const Scene& scene = *take.scene;
  const fap::Stream stream = sampledStream(take.sample, take.duration, take.fps);
  frames = static_cast<int64_t>(stream.frames.size());
  face::Face face = scene.face;
  for (face::Object& o : face.objects)
    o.morphs.clear();
  face::addMorphTargets(face, scene.rig, scene.sets, true);
  face::MorphAnimation animation =
      face::morphAnimation(face, scene.rig, scene.sets, stream.frames, take.fps, take.duration);
  animation.name = take.label;
  face.animations = {std::move(animation)};
  return face::faceBytes(face, true);
}

base::Status writeGlb(const Take& take, const std::string& path, TakeResult& result) {
  base::Result<std::string> bytes = takeGlbBytes(take, result.frames);
  if (!bytes) return base::Error{path, 0, 0, bytes.error().message};
  if (base::Status s = base::writeFileAtomic(path, bytes.value()); !s) return s;
  if (take.sound != nullptr) {
    result.sound_beside = soundBeside(path);
    if (base::Status s = audio::writeWav(result.sound_beside, *take.sound); !s) return s;
  }
  return base::Ok{};
}

}  // namespace toon::app
