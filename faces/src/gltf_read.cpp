// SPDX-License-Identifier: GPL-3.0-or-later
// Reading glTF faces (loadFace, parseFace); gltf_write.cpp writes them. These two are the only
// files that include tinygltf.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <optional>

#include "gltf_file.h"
#include "json_depth.h"
#include "toon/base/bounded_file.h"
#include "toon/face/gltf_io.h"

namespace toon::face {
namespace {

using base::Error;

// No face needs more; beyond these a file is corrupt or hostile.
constexpr size_t kMaxVertices = kMaxObjectVertices;
constexpr size_t kMaxIndices = kMaxObjectIndices;
constexpr size_t kMaxNodes = 100'000;
// A node hierarchy deeper than this is not a face (and would overflow the stack of a recursive
// walk); JSON deeper than kMaxJsonDepth is refused before tinygltf's recursive parse sees it.
constexpr int kMaxNodeDepth = 256;
constexpr int kMaxJsonDepth = 64;
// The .glb or .gltf file itself; each file a URI names; all the files one face names together.
constexpr size_t kMaxFileBytes = size_t{256} << 20;
constexpr size_t kMaxUriFileBytes = size_t{256} << 20;
constexpr size_t kMaxUriBytesTotal = size_t{512} << 20;

// Keeps images as their encoded bytes: toonface never decodes what it does not draw here.
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

// Reads a glTF node's transform.
glm::mat4 nodeMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i)
      glm::value_ptr(m)[i] = static_cast<float>(n.matrix[static_cast<size_t>(i)]);
    return m;
  }
  glm::mat4 m(1.0f);
  if (n.translation.size() == 3) {
    m = glm::translate(
        m, glm::vec3(static_cast<float>(n.translation[0]), static_cast<float>(n.translation[1]),
                     static_cast<float>(n.translation[2])));
  }
  if (n.rotation.size() == 4) {
    const glm::quat q(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                      static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2]));
    m = m * glm::mat4_cast(q);
  }
  if (n.scale.size() == 3) {
    m = glm::scale(m, glm::vec3(static_cast<float>(n.scale[0]), static_cast<float>(n.scale[1]),
                                static_cast<float>(n.scale[2])));
  }
  return m;
}

// "fp.3.5" (or "FP_3_5", "fp 3.5") → dense index.
std::optional<int> featurePointOfName(std::string_view name) {
  if (name.size() < 5) return std::nullopt;
  if (std::tolower(static_cast<unsigned char>(name[0])) != 'f' ||
      std::tolower(static_cast<unsigned char>(name[1])) != 'p') {
    return std::nullopt;
  }
  std::string rest(name.substr(2));
  if (!rest.empty() && (rest[0] == '.' || rest[0] == '_' || rest[0] == ' ')) rest.erase(0, 1);
  for (char& c : rest) {
    if (c == '_') c = '.';
  }
  const std::optional<fap::FeaturePointId> id = fap::featurePointByName(rest);
  if (!id) return std::nullopt;
  return fap::featurePointIndex(*id);
}

class Loader {
 public:
  Loader(const tinygltf::Model& model, std::string file) : m_(model), file_(std::move(file)) {}

  base::Result<Face> load() {
    face_.point_object.fill(-1);
    if (m_.nodes.size() > kMaxNodes)
      return fail("has " + std::to_string(m_.nodes.size()) + " nodes; at most 100000 are read");
    if (m_.scenes.empty()) return fail("has no scene");
    const int scene = m_.defaultScene >= 0 && m_.defaultScene < static_cast<int>(m_.scenes.size())
                          ? m_.defaultScene
                          : 0;
    face_.name = m_.scenes[static_cast<size_t>(scene)].name;
    visited_.assign(m_.nodes.size(), false);
    for (int root : m_.scenes[static_cast<size_t>(scene)].nodes) {
      if (auto err = addNode(root, -1, glm::mat4(1.0f), 1)) return *err;
    }
    for (const tinygltf::Material& gm : m_.materials) {
      Material mat;
      mat.name = gm.name;
      const auto& f = gm.pbrMetallicRoughness.baseColorFactor;
      if (f.size() == 4) {
        mat.base_color = glm::vec4(static_cast<float>(f[0]), static_cast<float>(f[1]),
                                   static_cast<float>(f[2]), static_cast<float>(f[3]));
      }
      const int tex = gm.pbrMetallicRoughness.baseColorTexture.index;
      if (tex >= 0 && tex < static_cast<int>(m_.textures.size())) {
        const int src = m_.textures[static_cast<size_t>(tex)].source;
        if (src >= 0 && src < static_cast<int>(m_.images.size())) mat.image = src;
      }
      face_.materials.push_back(std::move(mat));
    }
    for (const tinygltf::Image& gi : m_.images) {
      face_.images.push_back(
          Image{gi.name, gi.mimeType.empty() ? std::string("image/png") : gi.mimeType, gi.image});
    }
    return std::move(face_);
  }

 private:
  Error fail(const std::string& message) const { return Error{file_, 0, 0, message}; }
  Error failNode(int node, const std::string& message) const {
    return fail("node " + std::to_string(node) + " '" + m_.nodes[static_cast<size_t>(node)].name +
                "': " + message);
  }

  // Reads node `index` and, depth first, its children; `depth` is 1 for a scene's root nodes.
  std::optional<Error> addNode(int index, int parent, const glm::mat4& parent_world, int depth) {
    if (index < 0 || index >= static_cast<int>(m_.nodes.size())) {
      return fail("a scene or node refers to node " + std::to_string(index) +
                  ", which does not exist");
    }
    if (depth > kMaxNodeDepth) {
      return failNode(index, "is nested " + std::to_string(depth) + " levels deep; at most " +
                                 std::to_string(kMaxNodeDepth) + " are read");
    }
    if (visited_[static_cast<size_t>(index)])
      return failNode(index, "is reached twice (a cycle or a shared child)");
    visited_[static_cast<size_t>(index)] = true;
    const tinygltf::Node& gn = m_.nodes[static_cast<size_t>(index)];
    Node node;
    node.name = gn.name;
    node.parent = parent;
    if (!gn.matrix.empty() && gn.matrix.size() != 16)
      return failNode(index, "matrix must have 16 numbers");
    node.local = nodeMatrix(gn);
    for (int i = 0; i < 16; ++i) {
      if (!std::isfinite(glm::value_ptr(node.local)[i]))
        return failNode(index, "transform is not finite");
    }
    const glm::mat4 world = parent_world * node.local;
    const int me = static_cast<int>(face_.nodes.size());
    if (std::optional<int> fp = featurePointOfName(gn.name)) {
      node.feature_point = *fp;
      const auto i = static_cast<size_t>(*fp);
      if (face_.points.present[i])
        return failNode(index, "feature point " + gn.name + " appears twice");
      face_.points.present.set(i);
      face_.points.position[i] = {world[3][0], world[3][1], world[3][2]};
      if (parent >= 0) face_.point_object[i] = face_.nodes[static_cast<size_t>(parent)].object;
    }
    face_.nodes.push_back(node);
    if (gn.mesh >= 0) {
      if (gn.mesh >= static_cast<int>(m_.meshes.size()))
        return failNode(index,
                        "refers to mesh " + std::to_string(gn.mesh) + ", which does not exist");
      Object obj;
      obj.name = gn.name;
      obj.kind = objectKindByName(gn.name);
      obj.node = me;
      if (auto err = readMesh(index, m_.meshes[static_cast<size_t>(gn.mesh)], world, obj))
        return err;
      face_.nodes[static_cast<size_t>(me)].object = static_cast<int>(face_.objects.size());
      face_.objects.push_back(std::move(obj));
    }
    // (a node's object is set before its children are read, so a feature point below it finds it
    // above)
    for (int child : gn.children) {
      if (auto err = addNode(child, me, world, depth + 1)) return err;
    }
    return std::nullopt;
  }

  // Checks an accessor and returns a pointer to element 0 and the stride, or an error.
  std::optional<Error> accessorData(int node, const char* what, int index, int type,
                                    std::initializer_list<int> components,
                                    const unsigned char*& data, size_t& stride, size_t& count,
                                    int& component) {
    auto bad = [&](const std::string& why) {
      return failNode(node, std::string(what) + " accessor " + std::to_string(index) + " " + why);
    };
    if (index < 0 || index >= static_cast<int>(m_.accessors.size())) return bad("does not exist");
    const tinygltf::Accessor& a = m_.accessors[static_cast<size_t>(index)];
    if (a.type != type) return bad("has the wrong type");
    bool ok_component = false;
    for (int c : components)
      ok_component = ok_component || a.componentType == c;
    if (!ok_component) return bad("has the wrong component type");
    if (a.sparse.isSparse) return bad("is sparse, which faces do not use");
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m_.bufferViews.size()))
      return bad("has no buffer view");
    const tinygltf::BufferView& v = m_.bufferViews[static_cast<size_t>(a.bufferView)];
    if (v.buffer < 0 || v.buffer >= static_cast<int>(m_.buffers.size()))
      return bad("refers to a missing buffer");
    const tinygltf::Buffer& b = m_.buffers[static_cast<size_t>(v.buffer)];
    if (v.byteOffset > b.data.size() || v.byteLength > b.data.size() - v.byteOffset)
      return bad("has a buffer view past its buffer's end");
    const int s = a.ByteStride(v);
    const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    const int ncomp = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    if (s <= 0 || csize <= 0 || ncomp <= 0) return bad("has an invalid stride");
    const size_t elem = static_cast<size_t>(csize) * static_cast<size_t>(ncomp);
    if (a.count > kMaxVertices * 6) return bad("has an absurd count " + std::to_string(a.count));
    if (a.count > 0) {
      const size_t last = a.byteOffset + static_cast<size_t>(s) * (a.count - 1) + elem;
      if (a.byteOffset > v.byteLength || last > v.byteLength)
        return bad("reads past its buffer view");
    }
    data = b.data.data() + v.byteOffset + a.byteOffset;
    stride = static_cast<size_t>(s);
    count = a.count;
    component = a.componentType;
    return std::nullopt;
  }

  // Appends a primitive's triangles, over the object's vertices [base, base + count), as a submesh.
  std::optional<Error> readIndices(int node, const tinygltf::Primitive& p, size_t base,
                                   size_t count, Object& obj) {
    const unsigned char* data = nullptr;
    size_t stride = 0;
    int component = 0;
    Submesh sub;
    sub.first_index = static_cast<uint32_t>(obj.indices.size());
    sub.material =
        p.material >= 0 && p.material < static_cast<int>(m_.materials.size()) ? p.material : -1;
    if (p.indices >= 0) {
      size_t icount = 0;
      if (auto e = accessorData(
              node, "indices", p.indices, TINYGLTF_TYPE_SCALAR,
              {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
              data, stride, icount, component))
        return e;
      if (icount % 3 != 0) return failNode(node, "has an index count that is not a multiple of 3");
      if (obj.indices.size() + icount > kMaxIndices)
        return failNode(node, "has more than 24000000 indices");
      for (size_t i = 0; i < icount; ++i) {
        uint32_t v = 0;
        if (component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
          v = data[i * stride];
        } else if (component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
          uint16_t s;
          std::memcpy(&s, data + i * stride, 2);
          v = s;
        } else {
          std::memcpy(&v, data + i * stride, 4);
        }
        if (v >= count)
          return failNode(node, "index " + std::to_string(v) + " is past the " +
                                    std::to_string(count) + " vertices");
        obj.indices.push_back(static_cast<uint32_t>(base) + v);
      }
    } else {
      if (count % 3 != 0) return failNode(node, "has a vertex count that is not a multiple of 3");
      for (size_t i = 0; i < count; ++i)
        obj.indices.push_back(static_cast<uint32_t>(base + i));
    }
    sub.index_count = static_cast<uint32_t>(obj.indices.size()) - sub.first_index;
    obj.submeshes.push_back(sub);
    return std::nullopt;
  }

  std::optional<Error> readMesh(int node, const tinygltf::Mesh& mesh, const glm::mat4& world,
                                Object& obj) {
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
    // Primitives that share their vertex accessors (one per material over one vertex array, as
    // saveFace writes them) share the object's vertices too.
    std::map<std::map<std::string, int>, std::pair<size_t, size_t>> shared;  // base, count
    for (const tinygltf::Primitive& p : mesh.primitives) {
      if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != -1)
        return failNode(node, "has a primitive that is not a triangle list");
      auto pos = p.attributes.find("POSITION");
      if (pos == p.attributes.end()) return failNode(node, "has a primitive without POSITION");
      if (auto seen = shared.find(p.attributes); seen != shared.end()) {
        if (auto e = readIndices(node, p, seen->second.first, seen->second.second, obj)) return e;
        continue;
      }
      const unsigned char* data = nullptr;
      size_t stride = 0;
      size_t count = 0;
      int component = 0;
      if (auto e = accessorData(node, "POSITION", pos->second, TINYGLTF_TYPE_VEC3,
                                {TINYGLTF_COMPONENT_TYPE_FLOAT}, data, stride, count, component))
        return e;
      const size_t base = obj.positions.size();
      if (base + count > kMaxVertices) return failNode(node, "has more than 4000000 vertices");
      for (size_t i = 0; i < count; ++i) {
        float xyz[3];
        std::memcpy(xyz, data + i * stride, sizeof xyz);
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
          return failNode(node,
                          "POSITION " + std::to_string(i) + " is not finite (NaN or infinity)");
        }
        obj.positions.push_back(glm::vec3(world * glm::vec4(xyz[0], xyz[1], xyz[2], 1.0f)));
      }
      auto nrm = p.attributes.find("NORMAL");
      if (nrm != p.attributes.end()) {
        size_t ncount = 0;
        if (auto e = accessorData(node, "NORMAL", nrm->second, TINYGLTF_TYPE_VEC3,
                                  {TINYGLTF_COMPONENT_TYPE_FLOAT}, data, stride, ncount, component))
          return e;
        if (ncount != count) return failNode(node, "NORMAL and POSITION counts differ");
        for (size_t i = 0; i < count; ++i) {
          float xyz[3];
          std::memcpy(xyz, data + i * stride, sizeof xyz);
          glm::vec3 n = normal_matrix * glm::vec3(xyz[0], xyz[1], xyz[2]);
          const float len = glm::length(n);
          obj.normals.push_back(std::isfinite(len) && len > 0 ? n / len : glm::vec3(0, 0, 1));
        }
      }
      auto uv = p.attributes.find("TEXCOORD_0");
      if (uv != p.attributes.end()) {
        size_t ucount = 0;
        if (auto e = accessorData(node, "TEXCOORD_0", uv->second, TINYGLTF_TYPE_VEC2,
                                  {TINYGLTF_COMPONENT_TYPE_FLOAT}, data, stride, ucount, component))
          return e;
        if (ucount != count) return failNode(node, "TEXCOORD_0 and POSITION counts differ");
        if (obj.uvs.size() < base) obj.uvs.resize(base, glm::vec2(0));
        for (size_t i = 0; i < count; ++i) {
          float st[2];
          std::memcpy(st, data + i * stride, sizeof st);
          obj.uvs.push_back(std::isfinite(st[0]) && std::isfinite(st[1]) ? glm::vec2(st[0], st[1])
                                                                         : glm::vec2(0));
        }
      } else if (!obj.uvs.empty()) {
        obj.uvs.resize(base + count, glm::vec2(0));
      }
      shared[p.attributes] = {base, count};
      if (auto e = readIndices(node, p, base, count, obj)) return e;
    }
    if (obj.normals.size() != obj.positions.size()) {
      // Some primitive had no normals: compute them all from the triangles.
      obj.normals.assign(obj.positions.size(), glm::vec3(0));
      for (size_t t = 0; t + 2 < obj.indices.size(); t += 3) {
        const glm::vec3& a = obj.positions[obj.indices[t]];
        const glm::vec3 n = glm::cross(obj.positions[obj.indices[t + 1]] - a,
                                       obj.positions[obj.indices[t + 2]] - a);
        for (int k = 0; k < 3; ++k)
          obj.normals[obj.indices[t + static_cast<size_t>(k)]] += n;
      }
      for (glm::vec3& n : obj.normals) {
        const float len = glm::length(n);
        n = len > 0 ? n / len : glm::vec3(0, 0, 1);
      }
    }
    return std::nullopt;
  }

  const tinygltf::Model& m_;
  std::string file_;
  Face face_;
  std::vector<bool> visited_;
};

// The files a face's URIs name, as tinygltf asks for them: only regular files inside the face's
// folder (base::resolveInside), each and all together under a cap; a face read from memory names
// none. Refusals are kept, to be reported with the buffer or image that named the file.
struct UriFiles {
  bool from_memory = false;
  std::string folder;  // the face's folder, as its path gives it ("" = the current one)
  std::string root;    // the prefix tinygltf puts before each URI: the folder and a '/'
  size_t budget = kMaxUriBytesTotal;
  std::vector<std::pair<std::string, std::string>> refused;  // URI (decoded), why

  // The URI tinygltf joined to the face's folder, or nullopt for a path it made otherwise (its
  // second try is the current folder, which is not the face's).
  std::optional<std::string> uriOf(const std::string& joined) const {
    if (joined.compare(0, root.size(), root) != 0) return std::nullopt;
    return joined.substr(root.size());
  }

  static bool exists(const std::string& joined, void* self) {
    // Whether it may be read is for read() to say, so that the reason reaches the error.
    return static_cast<UriFiles*>(self)->uriOf(joined).has_value();
  }

  static bool read(std::vector<unsigned char>* out, std::string* err, const std::string& joined,
                   void* self) {
    UriFiles& f = *static_cast<UriFiles*>(self);
    const std::string uri = f.uriOf(joined).value_or(joined);
    auto refuse = [&](const std::string& why) {
      f.refused.emplace_back(uri, why);
      if (err != nullptr) *err = why;
      return false;
    };
    if (f.from_memory) return refuse("external files are not read for a face given as bytes");
    const base::Result<std::string> path = base::resolveInside(f.folder, uri);
    if (!path) return refuse(path.error().message);
    base::Result<std::string> bytes =
        base::readFileBounded(path.value(), std::min(kMaxUriFileBytes, f.budget));
    if (!bytes) {
      return refuse(bytes.error().message +
                    (f.budget < kMaxUriFileBytes ? " (all the files a face names together)" : ""));
    }
    f.budget -= bytes.value().size();
    out->assign(bytes.value().begin(), bytes.value().end());
    return true;
  }
};

// The error for a refused URI that stopped tinygltf (a buffer's: tinygltf names the joined path
// in its error), or nullopt.
std::optional<Error> refusedBuffer(const UriFiles& files, const std::string& err,
                                   const std::string& name) {
  for (const auto& [uri, why] : files.refused) {
    if (err.find(files.root + uri) != std::string::npos) {
      return Error{name, 0, 0, "buffer URI '" + uri + "': " + why};
    }
  }
  return std::nullopt;
}

// An image whose URI names a file that could not be read (tinygltf only warns and goes on), or
// nullopt.
std::optional<Error> unreadImage(const tinygltf::Model& model, const UriFiles& files,
                                 const std::string& name) {
  for (size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& im = model.images[i];
    if (im.uri.empty() || !im.image.empty() || im.uri.compare(0, 5, "data:") == 0) continue;
    std::string why = "cannot be read";
    for (const auto& [uri, reason] : files.refused) {
      if (uri == im.uri) why = reason;
    }
    if (why == "cannot be read" && !files.refused.empty()) why = files.refused.front().second;
    return Error{name, 0, 0,
                 "image " + std::to_string(i) + " '" + im.name + "' URI '" + im.uri + "': " + why};
  }
  return std::nullopt;
}

// The error for JSON nested too deeply for tinygltf's recursive parse, or nullopt. A .glb's JSON
// is its first chunk.
std::optional<Error> tooDeep(std::string_view bytes, bool binary, const std::string& name) {
  std::string_view json = bytes;
  if (binary) {
    if (bytes.size() < 20) return std::nullopt;  // tinygltf says what is wrong with it
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    json = bytes.substr(20, std::min<size_t>(length, bytes.size() - 20));
  }
  const std::optional<JsonTooDeep> deep = jsonTooDeep(json, kMaxJsonDepth);
  if (!deep) return std::nullopt;
  const std::string what =
      "JSON nests arrays and objects more than " + std::to_string(kMaxJsonDepth) + " levels deep";
  if (binary) {
    return Error{
        name, 0, 0,
        "its " + what + " (at byte " + std::to_string(deep->offset) + " of the JSON chunk)"};
  }
  return Error{name, deep->line, deep->column, what};
}

// Reads a face from the bytes of a .glb (binary) or .gltf file; `files` reads what its URIs name.
base::Result<Face> faceOfBytes(std::string_view bytes, bool binary, const std::string& name,
                               UriFiles& files) {
  if (auto e = tooDeep(bytes, binary, name)) return *e;
  tinygltf::TinyGLTF gltf;
  gltf.SetImageLoader(keepImageBytes, nullptr);
  tinygltf::FsCallbacks fs{};
  fs.FileExists = UriFiles::exists;
  fs.ExpandFilePath = [](const std::string& p, void*) { return p; };
  fs.ReadWholeFile = UriFiles::read;
  fs.WriteWholeFile = [](std::string*, const std::string&, const std::vector<unsigned char>&,
                         void*) { return false; };
  fs.user_data = &files;
  gltf.SetFsCallbacks(fs);
  tinygltf::Model model;
  std::string err;
  std::string warn;
  const std::string base_dir =
      files.root.size() > 1 ? files.root.substr(0, files.root.size() - 1) : files.root;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool ok = binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, data,
                                                     static_cast<unsigned>(bytes.size()), base_dir)
                         : gltf.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                                    static_cast<unsigned>(bytes.size()), base_dir);
  if (!ok) {
    if (auto e = refusedBuffer(files, err, name)) return *e;
    for (char& c : err) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    while (!err.empty() && err.back() == ' ')
      err.pop_back();
    return Error{name, 0, 0,
                 "not a readable glTF file: " + (err.empty() ? std::string("unknown error") : err)};
  }
  if (auto e = unreadImage(model, files, name)) return *e;
  Loader loader(model, name);
  base::Result<Face> face = loader.load();
  if (face && face.value().name.empty()) {
    const size_t slash = name.find_last_of('/');
    std::string stem = name.substr(slash == std::string::npos ? 0 : slash + 1);
    stem = stem.substr(0, stem.find_last_of('.'));
    face.value().name = stem;
  }
  return face;
}

}  // namespace

base::Result<Face> loadFace(const std::string& path) {
  const base::Result<bool> binary = isBinaryGltf(path);
  if (!binary) return binary.error();
  // A folder, a FIFO, a device or a file over the cap is refused before anything is allocated.
  const base::Result<std::string> bytes = base::readFileBounded(path, kMaxFileBytes);
  if (!bytes) return bytes.error();
  UriFiles files;
  files.folder = base::folderOf(path);
  files.root = (files.folder.empty() ? std::string(".") : files.folder) + "/";
  if (files.folder == "/") files.root = "/";
  return faceOfBytes(bytes.value(), binary.value(), path, files);
}

base::Result<Face> parseFace(std::string_view bytes, const std::string& name) {
  UriFiles files;
  files.from_memory = true;
  files.root = "/";
  const bool binary = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  return faceOfBytes(bytes, binary, name, files);
}

}  // namespace toon::face
