// Loading and saving faces as glTF 2.0 (.glb and .gltf) with tinygltf.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "toon/base/result.h"
#include "toon/face/face.h"

namespace toon::face {

// The reader's caps on one object (docs/formats.md); what toonface writes stays within them.
inline constexpr size_t kMaxObjectVertices = 4'000'000;
inline constexpr size_t kMaxObjectIndices = 24'000'000;

// Reads a face from a .glb or .gltf file: the default scene's nodes, their meshes (triangle
// primitives with POSITION, optional NORMAL and TEXCOORD_0), materials (base colour and texture)
// and the feature points, empty nodes named "fp.G.I" whose parent is the object they belong to.
// Malformed files (bad accessors, missing buffers, NaN positions, absurd counts) fail with the file
// and the node or accessor at fault.
base::Result<Face> loadFace(const std::string& path);

// The same from bytes in memory: binary glTF where they start with "glTF", else glTF JSON (whose
// buffers must then be embedded as data URIs). `name` names the source in errors.
base::Result<Face> parseFace(std::string_view bytes, const std::string& name);

// Writes a face as .glb (or .gltf with embedded buffers, by extension), atomically. Every node,
// object, material, image and feature point is written; loadFace(saved) gives the same face.
// Morph targets are stored sparse (moved vertices only) where that is smaller, and the face's
// animations as glTF animations: weights on the objects' nodes, rotation and translation on a
// node above each rigidly moving object ("motion.eye.L") and above the whole face ("motion.head").
base::Status saveFace(const std::string& path, const Face& face);

// The bytes saveFace writes: a .glb's (binary) or a .gltf's with its buffer embedded.
base::Result<std::string> faceBytes(const Face& face, bool binary);

}  // namespace toon::face
