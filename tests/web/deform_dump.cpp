// toon_deform_dump FACE.glb LINE: the native deformation of a face for one expression line (68
// values, FAP 1 and 2 packed), printed as JSON — per rig object its name and its deformed
// positions in the glTF object's vertex order (the rig's order turns on float rounding of the
// binding, which differs between compilers) — for the WebAssembly test (tests/web/wasm.sh) to
// compare the page's module with. `toon_deform_dump --textured IN.glb OUT.glb` writes the face
// with a textured skin instead (textured() below). Errors: one line, exit 1.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "toon/base/json_string.h"
#include "toon/face/deform.h"
#include "toon/face/gltf_io.h"
#include "toon/face/rig.h"
#include "toon/fap/expression_lines.h"

namespace {

// A 2 × 1 PNG, red on the left (u < 0.5), green on the right.
constexpr unsigned char kSplitPng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00, 0x00, 0x7b,
    0x40, 0xe8, 0xdd, 0x00, 0x00, 0x00, 0x0f, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8,
    0xcf, 0xc0, 0xc0, 0xf0, 0x9f, 0x01, 0x00, 0x07, 0xff, 0x01, 0xff, 0x01, 0x7f, 0x89, 0xa7,
    0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

// toon_deform_dump --textured IN.glb OUT.glb: the face with its skin textured by kSplitPng, the
// face's left (+x) on the green texel, for the page's texture test.
int textured(const char* in, const char* out) {
  using namespace toon;
  auto f = face::loadFace(in);
  if (!f) {
    std::fprintf(stderr, "%s\n", f.error().text().c_str());
    return 1;
  }
  face::Face& tf = f.value();
  const auto skin = face::findObject(tf, face::ObjectKind::skin);
  if (!skin) {
    std::fprintf(stderr, "%s: no skin\n", in);
    return 1;
  }
  tf.images.push_back({"split", "image/png", {std::begin(kSplitPng), std::end(kSplitPng)}});
  tf.materials.push_back({"textured", glm::vec4(1.0f), static_cast<int>(tf.images.size()) - 1});
  face::Object& obj = tf.objects[static_cast<size_t>(*skin)];
  for (face::Submesh& s : obj.submeshes)
    s.material = static_cast<int>(tf.materials.size()) - 1;
  obj.uvs.resize(obj.positions.size());
  for (size_t i = 0; i < obj.positions.size(); ++i)
    obj.uvs[i] = glm::vec2(obj.positions[i].x > 0 ? 0.75f : 0.25f, 0.5f);
  if (auto saved = face::saveFace(out, tf); !saved) {
    std::fprintf(stderr, "%s\n", saved.error().text().c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace toon;
  if (argc == 4 && std::string(argv[1]) == "--textured") return textured(argv[2], argv[3]);
  if (argc != 3) {
    std::fprintf(stderr, "usage: toon_deform_dump FACE.glb 'LINE OF 68 VALUES'\n");
    return 2;
  }
  auto face = face::loadFace(argv[1]);
  if (!face) {
    std::fprintf(stderr, "%s\n", face.error().text().c_str());
    return 1;
  }
  auto rig = face::buildRig(face.value());
  if (!rig) {
    std::fprintf(stderr, "%s\n", rig.error().text().c_str());
    return 1;
  }
  auto lines = fap::parseExpressionLines(argv[2], "line");
  if (!lines) {
    std::fprintf(stderr, "%s\n", lines.error().text().c_str());
    return 1;
  }
  if (lines.value().size() != 1) {
    std::fprintf(stderr, "line: %zu expression lines, not 1\n", lines.value().size());
    return 1;
  }
  face::Pose pose = face::restPose(rig.value());
  face::deform(rig.value(), lines.value()[0].frame, pose);
  std::string out = "{\"objects\": [";
  char buf[64];
  for (size_t o = 0; o < rig.value().objects.size(); ++o) {
    const auto& obj = face.value().objects[static_cast<size_t>(rig.value().objects[o].object)];
    out += o ? ",\n" : "\n";
    out += "{\"name\": " + base::jsonString(obj.name) + ", \"positions\": [";
    std::vector<glm::vec3> p(pose.positions[o].size());
    for (size_t v = 0; v < p.size(); ++v)
      p[rig.value().objects[o].source[v]] = pose.positions[o][v];
    for (size_t v = 0; v < p.size(); ++v) {
      for (int k = 0; k < 3; ++k) {
        std::snprintf(buf, sizeof buf, "%s%.9g", v + static_cast<size_t>(k) ? "," : "",
                      static_cast<double>(p[v][static_cast<glm::length_t>(k)]));
        out += buf;
      }
    }
    out += "]}";
  }
  out += "\n]}\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}
