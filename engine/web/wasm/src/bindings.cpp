// The page's WebAssembly module (embind): class Face over toon::webface::WebFace. Arrays come back
// as typed-array views into the module's memory (no copy, nothing allocated per frame); a view
// is valid until the memory grows, which only load() makes it do (engine/web/page/src/live_face.js
// fetches them again after a load). docs/web.md describes the module.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <string>

#include "toon/face/face.h"
#include "toon/webface/web_face.h"

namespace toon::webface {
namespace {

using emscripten::typed_memory_view;
using emscripten::val;

// One class for the page: the face, its arrays and the FAP track.
class Face {
 public:
  std::string load(const std::string& bytes, const std::string& name) {
    return face_.load(bytes, name);
  }
  int objectCount() const { return static_cast<int>(face_.rig().objects.size()); }
  std::string objectName(int o) const { return object(o).name; }
  std::string objectKind(int o) const { return std::string(face::objectKindName(object(o).kind)); }
  int vertexCount(int o) const { return static_cast<int>(rig(o).rest.size()); }
  // Float32Array(3 × #V): the deformed positions in face space, metres, rig vertex order.
  val positions(int o) const {
    const auto& p = face_.pose().positions[index(o)];
    return val(typed_memory_view(p.size() * 3, &p.data()->x));
  }
  // Float32Array(3 × #V): the deformed unit normals.
  val normals(int o) const {
    const auto& n = face_.pose().normals[index(o)];
    return val(typed_memory_view(n.size() * 3, &n.data()->x));
  }
  // Uint32Array(3 × #T): the triangles, rig vertex order.
  val indices(int o) const {
    const auto& i = rig(o).indices;
    return val(typed_memory_view(i.size(), i.data()));
  }
  // Uint32Array(#V): rig vertex i is the glTF object's vertex source[i].
  val source(int o) const {
    const auto& s = rig(o).source;
    return val(typed_memory_view(s.size(), s.data()));
  }
  // Float32Array(2 × #V), or empty where the object has no texture coordinates.
  val uvs(int o) const {
    const auto& u = face_.uvs(index(o));
    return val(typed_memory_view(u.size() * 2, u.empty() ? nullptr : &u.data()->x));
  }
  // Int32Array(3 × #submeshes): first index, index count, material (-1 = default).
  val submeshes(int o) const {
    const auto& s = face_.submeshes(index(o));
    return val(typed_memory_view(s.size(), s.data()));
  }
  int materialCount() const { return static_cast<int>(face_.face().materials.size()); }
  std::string materialName(int m) const { return material(m).name; }
  // Float32Array(4): linear RGBA.
  val materialColor(int m) const { return val(typed_memory_view(4, &material(m).base_color.x)); }
  int materialImage(int m) const { return material(m).image; }
  std::string imageMime(int i) const { return image(i).mime_type; }
  // Uint8Array: the image's encoded bytes (PNG or JPEG).
  val imageBytes(int i) const {
    const auto& b = image(i).bytes;
    return val(typed_memory_view(b.size(), b.data()));
  }
  // Int32Array(68) and Uint8Array(68): the FAP input (and what sampleAt sampled).
  val faps() { return val(typed_memory_view(face_.faps().size(), face_.faps().data())); }
  val mask() { return val(typed_memory_view(face_.mask().size(), face_.mask().data())); }
  void deform() { face_.deform(); }
  void setNormals(bool on) { face_.setNormals(on); }
  std::string pushFrame(double seconds) { return face_.pushFrame(seconds); }
  void sampleAt(double seconds) { face_.sampleAt(seconds); }
  void clearTrack() { face_.clearTrack(); }
  int trackSize() const { return static_cast<int>(face_.trackSize()); }
  double trackEnd() const { return face_.trackEnd(); }

 private:
  // Object indices from the page are checked: a bad one is a programmer's error, and asserts
  // vanish in the release build, so it reads object 0 rather than outside the arrays.
  size_t index(int o) const { return o >= 0 && o < objectCount() ? static_cast<size_t>(o) : 0; }
  const face::ObjectRig& rig(int o) const { return face_.rig().objects[index(o)]; }
  const face::Object& object(int o) const {
    return face_.face().objects[static_cast<size_t>(rig(o).object)];
  }
  const face::Material& material(int m) const {
    static const face::Material kDefault;
    const auto& all = face_.face().materials;
    return m >= 0 && static_cast<size_t>(m) < all.size() ? all[static_cast<size_t>(m)] : kDefault;
  }
  const face::Image& image(int i) const {
    static const face::Image kNone;
    const auto& all = face_.face().images;
    return i >= 0 && static_cast<size_t>(i) < all.size() ? all[static_cast<size_t>(i)] : kNone;
  }

  WebFace face_;
};

}  // namespace
}  // namespace toon::webface

EMSCRIPTEN_BINDINGS(toonface_face) {
  using toon::webface::Face;
  emscripten::constant("fapCount", toon::fap::kFapCount);
  emscripten::constant("trackCapacity", static_cast<int>(toon::webface::kTrackCapacity));
  emscripten::class_<Face>("Face")
      .constructor<>()
      .function("load", &Face::load)
      .function("objectCount", &Face::objectCount)
      .function("objectName", &Face::objectName)
      .function("objectKind", &Face::objectKind)
      .function("vertexCount", &Face::vertexCount)
      .function("positions", &Face::positions)
      .function("normals", &Face::normals)
      .function("indices", &Face::indices)
      .function("source", &Face::source)
      .function("uvs", &Face::uvs)
      .function("submeshes", &Face::submeshes)
      .function("materialCount", &Face::materialCount)
      .function("materialName", &Face::materialName)
      .function("materialColor", &Face::materialColor)
      .function("materialImage", &Face::materialImage)
      .function("imageMime", &Face::imageMime)
      .function("imageBytes", &Face::imageBytes)
      .function("faps", &Face::faps)
      .function("mask", &Face::mask)
      .function("deform", &Face::deform)
      .function("setNormals", &Face::setNormals)
      .function("pushFrame", &Face::pushFrame)
      .function("sampleAt", &Face::sampleAt)
      .function("clearTrack", &Face::clearTrack)
      .function("trackSize", &Face::trackSize)
      .function("trackEnd", &Face::trackEnd);
}
