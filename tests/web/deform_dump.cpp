// toon_deform_dump FACE.glb LINE: the native deformation of a face for one expression line (68
// values, FAP 1 and 2 packed), printed as JSON — per rig object its name and its deformed
// positions in the glTF object's vertex order (the rig's order turns on float rounding of the
// binding, which differs between compilers) — for the WebAssembly test (tests/web/wasm.sh) to
// compare the page's module with. Errors: one line, exit 1. SPDX-License-Identifier:
// GPL-3.0-or-later
#include <cstdio>
#include <string>
#include <vector>

#include "toon/base/json_string.h"
#include "toon/face/deform.h"
#include "toon/face/gltf_io.h"
#include "toon/face/rig.h"
#include "toon/fap/expression_lines.h"

int main(int argc, char** argv) {
  using namespace toon;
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
