// toon::webface::WebFace, what the page's WebAssembly module holds: one face loaded from glb bytes,
// its rig and pose, a FAP input buffer and a timed FAP track. The page reads positions, normals
// and the FAP values through typed-array views into these buffers (bindings.cpp), so a frame
// allocates nothing on either side.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "toon/anim/animation.h"
#include "toon/face/deform.h"
#include "toon/face/face.h"
#include "toon/face/rig.h"
#include "toon/fap/fap_table.h"

namespace toon::webface {

// Frames the track holds at most (four minutes at 25 fps): reserved at load, so that pushing a
// frame never grows the module's memory (which would detach the page's views).
inline constexpr size_t kTrackCapacity = 6000;

// The largest face the page loads: a .glb in the page's memory (the bundled ones are under 2 MiB;
// a file on disk may have 256 MiB, docs/formats.md).
inline constexpr size_t kMaxFaceBytes = size_t{64} << 20;

class WebFace {
 public:
  // Loads a face from .glb (or embedded .gltf) bytes and builds its rig; "" on success, else the
  // one-line error (`name` names the bytes in it). A failed load keeps the face loaded before.
  std::string load(std::string_view bytes, const std::string& name);
  bool loaded() const { return !rig_.objects.empty(); }

  const face::Face& face() const { return face_; }
  const face::Rig& rig() const { return rig_; }
  const face::Pose& pose() const { return pose_; }
  // Per rig object, its texture coordinates in rig vertex order (empty where it has none).
  const std::vector<glm::vec2>& uvs(size_t object) const { return uvs_[object]; }
  // Per rig object: its submeshes as (first index, index count, material) triples.
  const std::vector<int32_t>& submeshes(size_t object) const { return submeshes_[object]; }

  // The FAP input: 68 values in MPEG-4 order, FAP 1 and 2 packed as in expression lines
  // (fap::packViseme, fap::packExpression), the others in their units; and the mask, 1 where a
  // FAP was sent. The page writes them; sampleAt writes the sampled frame back.
  std::array<int32_t, fap::kFapCount>& faps() { return faps_; }
  std::array<uint8_t, fap::kFapCount>& mask() { return mask_; }

  // Deforms the face for the FAP input into the pose (normals too unless turned off).
  void deform();
  void setNormals(bool on) { normals_ = on; }

  // Appends the FAP input (values where the mask is set; the others hold) at `seconds` to the
  // track; "" or why it was refused (time not finite or before the last frame's, track full).
  // A full track first drops the frames before the last time sampled.
  std::string pushFrame(double seconds);
  // The track's frame at `seconds` (anim::sample) into the FAP input, then deform().
  void sampleAt(double seconds);
  void clearTrack();
  size_t trackSize() const { return track_.frames.size(); }
  // The last frame's time, or -1 where the track is empty.
  double trackEnd() const { return track_.times.empty() ? -1.0 : track_.times.back(); }

 private:
  face::Face face_;
  face::Rig rig_;
  face::Pose pose_;
  std::vector<std::vector<glm::vec2>> uvs_;
  std::vector<std::vector<int32_t>> submeshes_;
  std::array<int32_t, fap::kFapCount> faps_{};
  std::array<uint8_t, fap::kFapCount> mask_{};
  anim::TimedTrack track_;
  double sampled_ = 0.0;
  bool normals_ = true;
};

// A frame from 68 values as the page sends them (FAP 1 and 2 packed; a packed value out of range
// reads as neutral) and a mask (1 = sent).
fap::Frame frameOfValues(const std::array<int32_t, fap::kFapCount>& values,
                         const std::array<uint8_t, fap::kFapCount>& mask);

// The 68 values of a frame, FAP 1 and 2 packed.
std::array<int32_t, fap::kFapCount> valuesOfFrame(const fap::Frame& frame);

}  // namespace toon::webface
