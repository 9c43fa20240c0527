// SPDX-License-Identifier: GPL-3.0-or-later
// The only file that includes tinygltf.
#include "toon/face/gltf_io.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <optional>
#include <sstream>

#include "json_depth.h"
#include "toon/base/atomic_file.h"
#include "toon/base/bounded_file.h"

namespace toon::face {
namespace {

using fap::Error;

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

bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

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

bool isIdentity(const glm::mat4& m) {
  return m == glm::mat4(1.0f);
}

// glTF's JSON numbers are doubles.
std::vector<double> doubles(std::initializer_list<float> values) {
  std::vector<double> out;
  for (float v : values)
    out.push_back(static_cast<double>(v));
  return out;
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

  fap::Result<Face> load() {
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

// Appends bytes to the model's single buffer and returns a buffer view over them.
int addView(tinygltf::Model& m, const void* bytes, size_t size, int target) {
  auto& data = m.buffers[0].data;
  while (data.size() % 4 != 0)
    data.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = data.size();
  v.byteLength = size;
  v.target = target;
  const auto* p = static_cast<const unsigned char*>(bytes);
  data.insert(data.end(), p, p + size);
  m.bufferViews.push_back(v);
  return static_cast<int>(m.bufferViews.size()) - 1;
}

int addAccessor(tinygltf::Model& m, int view, int component, int type, size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

// A morph target's POSITION displacements as an accessor: sparse (the moved vertices' indices
// and displacements over implicit zeros) where that takes fewer bytes than one vec3 per vertex.
int addTarget(tinygltf::Model& m, const std::vector<glm::vec3>& d) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  std::vector<uint32_t> moved;
  for (size_t i = 0; i < d.size(); ++i) {
    lo = glm::min(lo, d[i]);
    hi = glm::max(hi, d[i]);
    if (d[i] != glm::vec3(0.0f)) moved.push_back(static_cast<uint32_t>(i));
  }
  int a = -1;
  if (moved.size() * (sizeof(uint32_t) + sizeof(glm::vec3)) < d.size() * sizeof(glm::vec3)) {
    // (the implicit zeros count in min and max)
    if (moved.size() < d.size()) {
      lo = glm::min(lo, glm::vec3(0.0f));
      hi = glm::max(hi, glm::vec3(0.0f));
    }
    a = addAccessor(m, -1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, d.size());
    tinygltf::Accessor& acc = m.accessors[static_cast<size_t>(a)];
    acc.sparse.isSparse = true;
    acc.sparse.count = static_cast<int>(moved.size());
    if (moved.empty()) {  // glTF's sparse needs one entry: vertex 0, moved by nothing
      moved.push_back(0);
      acc.sparse.count = 1;
    }
    std::vector<glm::vec3> values;
    for (uint32_t i : moved)
      values.push_back(d[i]);
    {
      acc.sparse.indices.bufferView = addView(m, moved.data(), moved.size() * sizeof(uint32_t), 0);
      acc.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
      acc.sparse.indices.byteOffset = 0;  // (tinygltf leaves them unset)
      acc.sparse.values.byteOffset = 0;
      acc.sparse.values.bufferView =
          addView(m, values.data(), values.size() * sizeof(glm::vec3), 0);
    }
  } else {
    const int view =
        addView(m, d.data(), d.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
    a = addAccessor(m, view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, d.size());
  }
  if (!d.empty()) {
    m.accessors[static_cast<size_t>(a)].minValues = doubles({lo.x, lo.y, lo.z});
    m.accessors[static_cast<size_t>(a)].maxValues = doubles({hi.x, hi.y, hi.z});
  }
  return a;
}

// A float accessor over `values` (count elements of `type`), with min and max where asked.
int addFloats(tinygltf::Model& m, const std::vector<float>& values, int type, size_t count,
              bool bounds) {
  const int view = addView(m, values.data(), values.size() * sizeof(float), 0);
  const int a = addAccessor(m, view, TINYGLTF_COMPONENT_TYPE_FLOAT, type, count);
  if (bounds && count > 0) {
    const size_t n = values.size() / count;
    std::vector<double> lo(n, 1e300), hi(n, -1e300);
    for (size_t i = 0; i < values.size(); ++i) {
      lo[i % n] = std::min(lo[i % n], static_cast<double>(values[i]));
      hi[i % n] = std::max(hi[i % n], static_cast<double>(values[i]));
    }
    m.accessors[static_cast<size_t>(a)].minValues = lo;
    m.accessors[static_cast<size_t>(a)].maxValues = hi;
  }
  return a;
}

// The animations' channels and samplers. `wrapper[o]` is the node that carries object o's rigid
// motion (-1 where none does), `head` the node of the head's, `parent_world[o]` the face-space
// transform above the wrapper; weights animate the object's own node.
void addAnimations(tinygltf::Model& m, const Face& face, const std::vector<int>& wrapper, int head,
                   const std::vector<glm::mat4>& parent_world) {
  for (const MorphAnimation& anim : face.animations) {
    if (anim.frames == 0 || !(anim.fps > 0)) continue;
    tinygltf::Animation ga;
    ga.name = anim.name;
    // Keys at k / fps; one more at the duration holds the last where the take lasts longer.
    std::vector<float> times;
    for (size_t k = 0; k < anim.frames; ++k)
      times.push_back(static_cast<float>(static_cast<double>(k) / anim.fps));
    const bool hold = anim.duration > static_cast<double>(times.back()) + 1e-6;
    if (hold) times.push_back(static_cast<float>(anim.duration));
    const int input = addFloats(m, times, TINYGLTF_TYPE_SCALAR, times.size(), true);
    auto channel = [&](int node, const char* path, const std::vector<float>& out, int type,
                       size_t count) {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = addFloats(m, out, type, count, false);
      sampler.interpolation = "LINEAR";
      ga.samplers.push_back(sampler);
      tinygltf::AnimationChannel c;
      c.sampler = static_cast<int>(ga.samplers.size()) - 1;
      c.target_node = node;
      c.target_path = path;
      ga.channels.push_back(c);
    };
    // A rigid track as the TRS of a node whose parent sits at `above` in face space.
    auto rigid = [&](int node, const RigidTrack& track, const glm::mat4& above) {
      if (track.rotation.size() != anim.frames || track.translation.size() != anim.frames) return;
      const glm::mat4 below = glm::inverse(above);
      std::vector<float> r, t;
      glm::quat previous(1, 0, 0, 0);
      for (size_t k = 0; k < times.size(); ++k) {
        const size_t f = std::min(k, anim.frames - 1);
        glm::mat4 motion = glm::mat4_cast(track.rotation[f]);
        motion[3] = glm::vec4(track.translation[f], 1.0f);
        const glm::mat4 local = below * motion * above;
        glm::quat q = glm::normalize(glm::quat_cast(glm::mat3(local)));
        if (glm::dot(q, previous) < 0) q = -q;  // the short way, key to key
        previous = q;
        r.insert(r.end(), {q.x, q.y, q.z, q.w});
        t.insert(t.end(), {local[3][0], local[3][1], local[3][2]});
      }
      channel(node, "rotation", r, TINYGLTF_TYPE_VEC4, times.size());
      channel(node, "translation", t, TINYGLTF_TYPE_VEC3, times.size());
    };
    if (head >= 0) rigid(head, anim.head, glm::mat4(1.0f));
    for (size_t o = 0; o < face.objects.size(); ++o) {
      const Object& obj = face.objects[o];
      if (o < anim.rigid.size() && wrapper[o] >= 0)
        rigid(wrapper[o], anim.rigid[o], parent_world[o]);
      if (o >= anim.weights.size() || obj.morphs.empty()) continue;
      const std::vector<float>& w = anim.weights[o];
      if (w.size() != anim.frames * obj.morphs.size()) continue;
      std::vector<float> out(w);
      if (hold) out.insert(out.end(), w.end() - static_cast<long>(obj.morphs.size()), w.end());
      channel(obj.node, "weights", out, TINYGLTF_TYPE_SCALAR, out.size());
    }
    if (!ga.channels.empty()) m.animations.push_back(ga);
  }
}

}  // namespace

namespace {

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
    const fap::Result<std::string> path = base::resolveInside(f.folder, uri);
    if (!path) return refuse(path.error().message);
    fap::Result<std::string> bytes =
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
fap::Result<Face> faceOfBytes(std::string_view bytes, bool binary, const std::string& name,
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
  fap::Result<Face> face = loader.load();
  if (face && face.value().name.empty()) {
    const size_t slash = name.find_last_of('/');
    std::string stem = name.substr(slash == std::string::npos ? 0 : slash + 1);
    stem = stem.substr(0, stem.find_last_of('.'));
    face.value().name = stem;
  }
  return face;
}

// The nodes the animations move, then the animations: a node above each object that moves
// rigidly ("motion.eye.L"), one above the whole face ("motion.head"), and TRS instead of a
// matrix on the nodes whose weights are animated (glTF forbids a matrix on an animated node).
void addMotionNodes(tinygltf::Model& m, tinygltf::Scene& scene, const Face& face,
                    const std::vector<glm::mat4>& world) {
  auto replace = [](std::vector<int>& list, int from, int to) {
    std::replace(list.begin(), list.end(), from, to);
  };
  std::vector<int> wrapper(face.objects.size(), -1);
  std::vector<glm::mat4> above(face.objects.size(), glm::mat4(1.0f));
  bool head_moves = false;
  for (const MorphAnimation& a : face.animations)
    head_moves = head_moves || !a.head.rotation.empty();
  for (size_t o = 0; o < face.objects.size(); ++o) {
    bool moves = false;
    for (const MorphAnimation& a : face.animations)
      moves = moves || (o < a.rigid.size() && !a.rigid[o].rotation.empty());
    const int node = face.objects[o].node;
    if (!moves || node < 0) continue;
    const int parent = face.nodes[static_cast<size_t>(node)].parent;
    tinygltf::Node w;
    w.name = "motion." + face.objects[o].name;
    w.children = {node};
    m.nodes.push_back(w);
    const int me = static_cast<int>(m.nodes.size()) - 1;
    if (parent >= 0) {
      replace(m.nodes[static_cast<size_t>(parent)].children, node, me);
      above[o] = world[static_cast<size_t>(parent)];
    } else {
      replace(scene.nodes, node, me);
    }
    wrapper[o] = me;
  }
  for (const Object& obj : face.objects) {
    tinygltf::Node& gn = m.nodes[static_cast<size_t>(obj.node)];
    if (obj.morphs.empty() || gn.matrix.empty()) continue;
    glm::mat4 local;
    for (int k = 0; k < 16; ++k)
      glm::value_ptr(local)[k] = static_cast<float>(gn.matrix[static_cast<size_t>(k)]);
    const glm::vec3 scale(glm::length(glm::vec3(local[0])), glm::length(glm::vec3(local[1])),
                          glm::length(glm::vec3(local[2])));
    const glm::quat q = glm::normalize(
        glm::quat_cast(glm::mat3(glm::vec3(local[0]) / scale.x, glm::vec3(local[1]) / scale.y,
                                 glm::vec3(local[2]) / scale.z)));
    gn.matrix.clear();
    gn.translation = doubles({local[3][0], local[3][1], local[3][2]});
    gn.rotation = doubles({q.x, q.y, q.z, q.w});
    gn.scale = doubles({scale.x, scale.y, scale.z});
  }
  int head = -1;
  if (head_moves) {
    tinygltf::Node h;
    h.name = "motion.head";
    h.children = scene.nodes;
    m.nodes.push_back(h);
    head = static_cast<int>(m.nodes.size()) - 1;
    scene.nodes = {head};
  }
  addAnimations(m, face, wrapper, head, above);
}

}  // namespace

fap::Result<Face> loadFace(const std::string& path) {
  const bool binary = endsWith(path, ".glb") || endsWith(path, ".GLB");
  if (!binary && !endsWith(path, ".gltf") && !endsWith(path, ".GLTF")) {
    return Error{path, 0, 0, "unknown format: expected a .glb or .gltf file"};
  }
  // A folder, a FIFO, a device or a file over the cap is refused before anything is allocated.
  const fap::Result<std::string> bytes = base::readFileBounded(path, kMaxFileBytes);
  if (!bytes) return bytes.error();
  UriFiles files;
  files.folder = base::folderOf(path);
  files.root = (files.folder.empty() ? std::string(".") : files.folder) + "/";
  if (files.folder == "/") files.root = "/";
  return faceOfBytes(bytes.value(), binary, path, files);
}

fap::Result<Face> parseFace(std::string_view bytes, const std::string& name) {
  UriFiles files;
  files.from_memory = true;
  files.root = "/";
  const bool binary = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  return faceOfBytes(bytes, binary, name, files);
}

fap::Status saveFace(const std::string& path, const Face& face) {
  const bool binary = endsWith(path, ".glb") || endsWith(path, ".GLB");
  if (!binary && !endsWith(path, ".gltf") && !endsWith(path, ".GLTF")) {
    return Error{path, 0, 0, "unknown format: expected a .glb or .gltf file"};
  }
  fap::Result<std::string> bytes = faceBytes(face, binary);
  if (!bytes) return Error{path, 0, 0, bytes.error().message};
  return base::writeFileAtomic(path, bytes.value());
}

fap::Result<std::string> faceBytes(const Face& face, bool binary) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "toonface";
  m.buffers.emplace_back();
  for (const Image& img : face.images) {
    tinygltf::Image gi;
    gi.name = img.name;
    gi.mimeType = img.mime_type;
    gi.bufferView = addView(m, img.bytes.data(), img.bytes.size(), 0);
    m.images.push_back(gi);
    tinygltf::Texture t;
    t.source = static_cast<int>(m.images.size()) - 1;
    m.textures.push_back(t);
  }
  for (const Material& mat : face.materials) {
    tinygltf::Material gm;
    gm.name = mat.name;
    gm.pbrMetallicRoughness.baseColorFactor =
        doubles({mat.base_color.r, mat.base_color.g, mat.base_color.b, mat.base_color.a});
    gm.pbrMetallicRoughness.metallicFactor = 0.0;
    gm.pbrMetallicRoughness.roughnessFactor = 1.0;
    if (mat.image >= 0) gm.pbrMetallicRoughness.baseColorTexture.index = mat.image;
    m.materials.push_back(gm);
  }
  // World transforms, to take positions back from face space into each node's own.
  std::vector<glm::mat4> world(face.nodes.size());
  for (size_t i = 0; i < face.nodes.size(); ++i)
    world[i] = worldTransform(face, static_cast<int>(i));

  tinygltf::Scene scene;
  scene.name = face.name;
  for (size_t i = 0; i < face.nodes.size(); ++i) {
    const Node& n = face.nodes[i];
    tinygltf::Node gn;
    gn.name = n.name;
    glm::mat4 local = n.local;
    if (n.feature_point >= 0) {
      // A feature point's node sits where the point is, whatever edits moved it.
      const auto& p = face.points.position[static_cast<size_t>(n.feature_point)];
      const glm::mat4 parent_world =
          n.parent >= 0 ? world[static_cast<size_t>(n.parent)] : glm::mat4(1.0f);
      const glm::vec3 in_parent =
          glm::vec3(glm::inverse(parent_world) * glm::vec4(p[0], p[1], p[2], 1.0f));
      local = glm::translate(glm::mat4(1.0f), in_parent);
    }
    if (!isIdentity(local)) {
      gn.matrix.resize(16);
      for (int k = 0; k < 16; ++k)
        gn.matrix[static_cast<size_t>(k)] = static_cast<double>(glm::value_ptr(local)[k]);
    }
    if (n.object >= 0) {
      const Object& obj = face.objects[static_cast<size_t>(n.object)];
      const glm::mat4 to_local = glm::inverse(world[i]);
      const glm::mat3 normal_to_local = glm::transpose(glm::inverse(glm::mat3(to_local)));
      const bool identity = isIdentity(world[i]);
      std::vector<glm::vec3> pos(obj.positions);
      std::vector<glm::vec3> nrm(obj.normals);
      if (!identity) {
        for (glm::vec3& p : pos)
          p = glm::vec3(to_local * glm::vec4(p, 1.0f));
        for (glm::vec3& v : nrm)
          v = glm::normalize(normal_to_local * v);
      }
      tinygltf::Mesh mesh;
      mesh.name = obj.name;
      const int pv =
          addView(m, pos.data(), pos.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
      const int pa =
          addAccessor(m, pv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, pos.size());
      glm::vec3 lo(1e30f);
      glm::vec3 hi(-1e30f);
      for (const glm::vec3& p : pos) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      if (!pos.empty()) {
        m.accessors[static_cast<size_t>(pa)].minValues = doubles({lo.x, lo.y, lo.z});
        m.accessors[static_cast<size_t>(pa)].maxValues = doubles({hi.x, hi.y, hi.z});
      }
      const int nv =
          addView(m, nrm.data(), nrm.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
      const int na =
          addAccessor(m, nv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, nrm.size());
      int ua = -1;
      if (!obj.uvs.empty()) {
        const int uv = addView(m, obj.uvs.data(), obj.uvs.size() * sizeof(glm::vec2),
                               TINYGLTF_TARGET_ARRAY_BUFFER);
        ua = addAccessor(m, uv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, obj.uvs.size());
      }
      // Morph targets: POSITION displacements in the node's frame, shared by the primitives.
      std::vector<int> morph_accessors;
      tinygltf::Value::Array names, mpeg4_names;
      bool has_mpeg4 = false;
      for (const MorphTarget& t : obj.morphs) {
        if (t.deltas.size() != obj.positions.size()) continue;
        std::vector<glm::vec3> d(t.deltas);
        if (!identity) {
          const glm::mat3 linear(to_local);
          for (glm::vec3& v : d)
            v = linear * v;
        }
        morph_accessors.push_back(addTarget(m, d));
        names.emplace_back(t.name);
        mpeg4_names.emplace_back(t.mpeg4_name);
        has_mpeg4 = has_mpeg4 || !t.mpeg4_name.empty();
      }
      if (!morph_accessors.empty()) {
        mesh.weights.assign(morph_accessors.size(), 0.0);
        tinygltf::Value::Object extras;
        extras["targetNames"] = tinygltf::Value(names);
        if (has_mpeg4) extras["mpeg4Names"] = tinygltf::Value(mpeg4_names);
        mesh.extras = tinygltf::Value(extras);
      }
      // The indices of all primitives share one view; each primitive reads its own range.
      const int iv = addView(m, obj.indices.data(), obj.indices.size() * sizeof(uint32_t),
                             TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      for (const Submesh& s : obj.submeshes) {
        tinygltf::Primitive prim;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        prim.attributes["POSITION"] = pa;
        prim.attributes["NORMAL"] = na;
        if (ua >= 0) prim.attributes["TEXCOORD_0"] = ua;
        for (int ta : morph_accessors)
          prim.targets.push_back({{"POSITION", ta}});
        prim.indices = addAccessor(m, iv, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                   TINYGLTF_TYPE_SCALAR, s.index_count);
        m.accessors[static_cast<size_t>(prim.indices)].byteOffset =
            s.first_index * sizeof(uint32_t);
        prim.material = s.material;
        mesh.primitives.push_back(prim);
      }
      m.meshes.push_back(mesh);
      gn.mesh = static_cast<int>(m.meshes.size()) - 1;
    }
    m.nodes.push_back(gn);
  }
  for (size_t i = 0; i < face.nodes.size(); ++i) {
    const int parent = face.nodes[i].parent;
    if (parent >= 0) {
      m.nodes[static_cast<size_t>(parent)].children.push_back(static_cast<int>(i));
    } else {
      scene.nodes.push_back(static_cast<int>(i));
    }
  }
  // Feature points without a node (added by an edit) become nodes under their object.
  for (int i = 0; i < fap::kFeaturePointCount; ++i) {
    if (!face.points.present[static_cast<size_t>(i)]) continue;
    bool has_node = false;
    for (const Node& n : face.nodes)
      has_node = has_node || n.feature_point == i;
    if (has_node) continue;
    tinygltf::Node gn;
    gn.name = "fp." + fap::featurePointName(fap::featurePointAt(i));
    const auto& p = face.points.position[static_cast<size_t>(i)];
    const int obj = face.point_object[static_cast<size_t>(i)];
    const int parent = obj >= 0 ? face.objects[static_cast<size_t>(obj)].node : -1;
    const glm::mat4 parent_world =
        parent >= 0 ? world[static_cast<size_t>(parent)] : glm::mat4(1.0f);
    const glm::vec3 at = glm::vec3(glm::inverse(parent_world) * glm::vec4(p[0], p[1], p[2], 1.0f));
    gn.translation = doubles({at.x, at.y, at.z});
    m.nodes.push_back(gn);
    const int me = static_cast<int>(m.nodes.size()) - 1;
    if (parent >= 0) {
      m.nodes[static_cast<size_t>(parent)].children.push_back(me);
    } else {
      scene.nodes.push_back(me);
    }
  }
  if (!face.animations.empty()) addMotionNodes(m, scene, face, world);
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&m, out, false, binary)) {
    return Error{face.name, 0, 0, "tinygltf could not write the face"};
  }
  return out.str();
}

}  // namespace toon::face
