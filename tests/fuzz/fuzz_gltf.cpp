// libFuzzer target for the face reader (glTF through tinygltf, then toonface's checks): never
// crash; whatever loads either builds a rig that deforms, or says why it cannot be animated; it is
// checked (face check), prepared (face prepare) and, where it has all 84 points, its points are
// proposed again from its own layout (face fit).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "toon/face/deform.h"
#include "toon/face/face_check.h"
#include "toon/face/face_fit.h"
#include "toon/face/face_prepare.h"
#include "toon/face/gltf_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 20)) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto face = toon::face::parseFace(bytes, "fuzz.glb");
  if (!face) {
    if (face.error().message.empty()) std::abort();
    return 0;
  }
  const toon::face::FaceReport report = toon::face::checkFace(face.value());
  // An animatable face has a rig (face check also asks for a skin, which the rig does not).
  if (report.animatable() && !toon::face::buildRig(face.value())) std::abort();
  if (face.value().points.present.all()) {
    const toon::face::Face* faces[] = {&face.value()};
    auto layout = toon::face::pointTemplate(faces);
    if (layout) {
      toon::face::Face blank = face.value();
      blank.points.present.reset();
      (void)toon::face::fittedFace(blank, layout.value(), {});
    }
  }
  if (report.animatable()) {
    auto prepared = toon::face::preparedFace(face.value(), {});
    if (prepared && !toon::face::buildRig(prepared.value())) std::abort();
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
