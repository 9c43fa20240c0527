// SPDX-License-Identifier: GPL-3.0-or-later
// Writing glTF faces (saveFace, faceBytes) with their morph targets and animations; gltf_read.cpp
// reads them.
#include <tiny_gltf.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <sstream>

#include "gltf_file.h"
#include "toon/base/atomic_file.h"
#include "toon/face/gltf_io.h"

namespace toon::face {
namespace {

using base::Error;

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

base::Status saveFace(const std::string& path, const Face& face) {
  const base::Result<bool> binary = isBinaryGltf(path);
  if (!binary) return binary.error();
  base::Result<std::string> bytes = faceBytes(face, binary.value());
  if (!bytes) return Error{path, 0, 0, bytes.error().message};
  return base::writeFileAtomic(path, bytes.value());
}

base::Result<std::string> faceBytes(const Face& face, bool binary) {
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
