// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/webface/web_face.h"

#include <utility>

#include "toon/base/result.h"
#include "toon/face/gltf_io.h"
#include "toon/fap/expression.h"
#include "toon/fap/viseme.h"

namespace toon::webface {

fap::Frame frameOfValues(const std::array<int32_t, fap::kFapCount>& values,
                         const std::array<uint8_t, fap::kFapCount>& mask) {
  fap::Frame frame;
  for (size_t i = 0; i < fap::kFapCount; ++i) {
    frame.mask[i] = mask[i] != 0;
    if (i >= 2) frame.values[i] = values[i];
  }
  if (auto v = fap::unpackViseme(values[0])) frame.viseme = *v;
  if (auto e = fap::unpackExpression(values[1])) frame.expression = *e;
  return frame;
}

std::array<int32_t, fap::kFapCount> valuesOfFrame(const fap::Frame& frame) {
  std::array<int32_t, fap::kFapCount> out = frame.values;
  out[0] = fap::packViseme(frame.viseme);
  out[1] = fap::packExpression(frame.expression);
  return out;
}

std::string WebFace::load(std::string_view bytes, const std::string& name) {
  if (bytes.size() > kMaxFaceBytes) {
    return base::Error{name, 0, 0,
                       std::to_string(bytes.size()) + " bytes; the page loads faces of at most " +
                           std::to_string(kMaxFaceBytes >> 20) + " MiB"}
        .text();
  }
  auto face = face::parseFace(bytes, name);
  if (!face) return face.error().text();
  auto rig = face::buildRig(face.value());
  if (!rig) return rig.error().text();
  face_ = std::move(face.value());
  rig_ = std::move(rig.value());
  pose_ = face::restPose(rig_);
  uvs_.assign(rig_.objects.size(), {});
  submeshes_.assign(rig_.objects.size(), {});
  for (size_t o = 0; o < rig_.objects.size(); ++o) {
    const face::ObjectRig& r = rig_.objects[o];
    const face::Object& obj = face_.objects[static_cast<size_t>(r.object)];
    if (obj.uvs.size() == obj.positions.size()) {
      for (uint32_t s : r.source)
        uvs_[o].push_back(obj.uvs[s]);
    }
    // The rig keeps the object's triangles in their order, so the submeshes' ranges hold.
    for (const face::Submesh& s : obj.submeshes) {
      submeshes_[o].insert(submeshes_[o].end(), {static_cast<int32_t>(s.first_index),
                                                 static_cast<int32_t>(s.index_count), s.material});
    }
  }
  faps_.fill(0);
  mask_.fill(0);
  track_ = {};
  track_.times.reserve(kTrackCapacity);
  track_.frames.reserve(kTrackCapacity);
  sampled_ = 0.0;
  return "";
}

void WebFace::deform() {
  if (!loaded()) return;
  face::deform(rig_, frameOfValues(faps_, mask_), pose_, normals_);
}

std::string WebFace::pushFrame(double seconds) {
  if (track_.frames.size() >= kTrackCapacity) anim::dropBefore(track_, sampled_);
  if (track_.frames.size() >= kTrackCapacity) {
    return "the FAP track is full (" + std::to_string(kTrackCapacity) +
           " frames ahead of the time sampled): sample it or clear it";
  }
  if (!anim::append(track_, seconds, frameOfValues(faps_, mask_))) {
    return "a FAP frame at " + std::to_string(seconds) + " s comes before the track's last (" +
           std::to_string(trackEnd()) + " s) or is not a time";
  }
  return "";
}

void WebFace::sampleAt(double seconds) {
  const fap::Frame frame = anim::sample(track_, seconds);
  faps_ = valuesOfFrame(frame);
  for (size_t i = 0; i < fap::kFapCount; ++i)
    mask_[i] = frame.mask[i] ? 1 : 0;
  if (seconds > sampled_) sampled_ = seconds;
  deform();
}

void WebFace::clearTrack() {
  track_.times.clear();
  track_.frames.clear();
  sampled_ = 0.0;
}

}  // namespace toon::webface
