// libFuzzer target for the face reader (glTF through tinygltf, then toonface's checks): never
// crash; whatever loads either builds a rig that deforms, or says why it cannot be animated.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "toon/face/deform.h"
#include "toon/face/gltf_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 20)) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto face = toon::face::parseFace(bytes, "fuzz.glb");
  if (!face) {
    if (face.error().message.empty()) std::abort();
    return 0;
  }
  auto rig = toon::face::buildRig(face.value());
  if (!rig) return 0;
  toon::face::Pose pose = toon::face::restPose(rig.value());
  toon::fap::Frame frame;
  for (size_t i = 2; i < toon::fap::kFapCount; ++i)
    frame.values[i] = static_cast<int32_t>(i * 37) - 1200;
  toon::face::deform(rig.value(), frame, pose);
  return 0;
}
