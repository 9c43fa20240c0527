// Helpers shared by the face suites: the bundled faces and their rigs, loaded once.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <doctest/doctest.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "../bundled_faces.h"
#include "toon/face/deform.h"
#include "toon/face/gltf_io.h"

namespace toon::test {

struct LoadedFace {
  std::string name;
  face::Face face;
  face::Rig rig;
};

inline std::string modelPath(const std::string& name) {
  return std::string(TOON_SOURCE_DIR) + "/faces/models/" + name + ".glb";
}

// The bundled faces, loaded and rigged once for the whole run.
inline const std::vector<LoadedFace>& bundledFaces() {
  static const std::vector<LoadedFace> faces = [] {
    std::vector<LoadedFace> out;
    for (const char* name : test::kBundledFaces) {
      auto f = face::loadFace(modelPath(name));
      REQUIRE_MESSAGE(f.ok(), (f.ok() ? "" : f.error().text()));
      auto r = face::buildRig(f.value());
      REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().text()));
      out.push_back({name, std::move(f.value()), std::move(r.value())});
    }
    return out;
  }();
  return faces;
}

inline fap::Frame frameWith(std::initializer_list<std::pair<fap::Fap, int32_t>> values) {
  fap::Frame f;
  for (auto [fap_id, v] : values)
    fap::setValue(f, fap_id, v);
  return f;
}

// The rig vertex of an object lying exactly on a point, if any.
inline std::optional<size_t> vertexAt(const face::ObjectRig& o, glm::vec3 p) {
  for (size_t i = 0; i < o.rest.size(); ++i) {
    if (glm::length(o.rest[i] - p) < 1e-7f) return i;
  }
  return std::nullopt;
}

inline size_t objectOf(const face::Face& f, face::ObjectKind kind) {
  auto i = face::findObject(f, kind);
  REQUIRE(i.has_value());
  return static_cast<size_t>(*i);
}

}  // namespace toon::test
