// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/gltf_io.h"

#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "face_test_util.h"
#include "toon/face/face_check.h"
#include "toon/face/face_edit.h"

using namespace toon;
using namespace toon::face;

namespace {

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

// A one-triangle glTF with the given positions and accessor count, written to a temp file.
std::string triangleGltf(const std::string& name, const float (&xyz)[9],
                         const std::string& count = "3", const std::string& buffer_index = "0",
                         const std::string& nodes = R"([{"name":"skin","mesh":0}])",
                         const std::string& indices = "") {
  std::string bin(reinterpret_cast<const char*>(xyz), sizeof xyz);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("toonface-" + std::to_string(getpid()) + "-" + name + ".gltf"))
                               .string();
  std::ofstream out(path);
  out << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,"nodes":)" << nodes
      << R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0})" << indices << R"(}]}],)"
      << R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" << count
      << R"(,"type":"VEC3"},{"bufferView":1,"componentType":5125,"count":3,"type":"SCALAR"}],)"
      << R"("bufferViews":[{"buffer":)" << buffer_index
      << R"(,"byteLength":36},{"buffer":1,"byteLength":12}],)"
      << R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)"
      << base64(bin) << R"("},)"
      << R"({"byteLength":12,"uri":"data:application/octet-stream;base64,)"
      << base64(std::string("\x00\x00\x00\x00\x01\x00\x00\x00\x07\x00\x00\x00", 12)) << R"("}]})";
  return path;
}

void checkRejected(const std::string& path, const std::string& fragment) {
  auto f = loadFace(path);
  REQUIRE_FALSE(f.ok());
  INFO(f.error().text());
  CHECK(f.error().text().find(path) == 0);
  CHECK(f.error().text().find(fragment) != std::string::npos);
  CHECK(f.error().text().find('\n') == std::string::npos);
  std::filesystem::remove(path);
}

}  // namespace

TEST_CASE("loadFace: the bundled faces have every object kind they need and all 84 points") {
  for (const auto& lf : test::bundledFaces()) {
    INFO(lf.name);
    CHECK(lf.face.points.present.count() == 84);
    for (ObjectKind k :
         {ObjectKind::skin, ObjectKind::eyeball_l, ObjectKind::eyeball_r, ObjectKind::lid_upper_l,
          ObjectKind::lid_lower_r, ObjectKind::brow_l, ObjectKind::nose, ObjectKind::lip_upper,
          ObjectKind::lip_lower, ObjectKind::teeth_upper, ObjectKind::teeth_lower,
          ObjectKind::tongue, ObjectKind::ear_l, ObjectKind::ear_r, ObjectKind::mouth_cavity,
          ObjectKind::hair}) {
      CHECK(findObject(lf.face, k).has_value());
    }
    const FaceReport report = checkFace(lf.face);
    CHECK(report.animatable());
    CHECK(report.missing.empty());
  }
  // Sizes that keep the faces quick to deform and draw: pip and bo small, olli the dense one.
  for (const auto& lf : test::bundledFaces()) {
    INFO(lf.name);
    size_t vertices = 0;
    for (const auto& o : lf.face.objects)
      vertices += o.positions.size();
    const bool dense = lf.name == "olli";
    CHECK(vertices > (dense ? 25000u : 8000u));
    CHECK(vertices < (dense ? 40000u : 19000u));
  }
}

TEST_CASE("bundled faces: the suites' list is every face in faces/models/") {
  std::vector<std::string> in_folder, listed;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(TOON_SOURCE_DIR) + "/faces/models")) {
    if (e.path().extension() == ".glb") in_folder.push_back(e.path().stem().string());
  }
  for (const char* name : test::kBundledFaces)
    listed.emplace_back(name);
  std::sort(in_folder.begin(), in_folder.end());
  std::sort(listed.begin(), listed.end());
  CHECK(in_folder == listed);
}

TEST_CASE("objectKindByName: Blender-style names and aliases") {
  CHECK(objectKindByName("eye.L") == ObjectKind::eyeball_l);
  CHECK(objectKindByName("Eyeball_R.001") == ObjectKind::eyeball_r);
  CHECK(objectKindByName("left eye") == ObjectKind::eyeball_l);
  CHECK(objectKindByName("Head") == ObjectKind::skin);
  CHECK(objectKindByName("lid.upper.L") == ObjectKind::lid_upper_l);
  CHECK(objectKindByName("teeth_lower") == ObjectKind::teeth_lower);
  CHECK(objectKindByName("hat") == ObjectKind::extra);
  for (int k = 1; k < kObjectKindCount; ++k) {
    CHECK(objectKindByName(objectKindName(static_cast<ObjectKind>(k))) ==
          static_cast<ObjectKind>(k));
  }
}

TEST_CASE("saveFace: a face saves to .glb and .gltf and loads back the same") {
  const Face& face = test::bundledFaces()[0].face;
  for (const char* ext : {".glb", ".gltf"}) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("toonface-save-" + std::to_string(getpid()) + ext))
                                 .string();
    REQUIRE(saveFace(path, face).ok());
    auto back = loadFace(path);
    REQUIRE(back.ok());
    REQUIRE(back.value().objects.size() == face.objects.size());
    for (size_t i = 0; i < face.objects.size(); ++i) {
      CHECK(back.value().objects[i].name == face.objects[i].name);
      CHECK(back.value().objects[i].positions == face.objects[i].positions);
      CHECK(back.value().objects[i].indices == face.objects[i].indices);
      CHECK(back.value().objects[i].submeshes.size() == face.objects[i].submeshes.size());
    }
    CHECK(back.value().points.position == face.points.position);
    CHECK(back.value().point_object == face.point_object);
    CHECK(back.value().materials.size() == face.materials.size());
    CHECK(back.value().materials[1].base_color == face.materials[1].base_color);
    std::filesystem::remove(path);
  }
}

TEST_CASE("loadFace rejects malformed glTF with the file and what is wrong") {
  const float ok[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::string idx = R"(,"indices":1)";
  checkRejected(triangleGltf("count", ok, "7"), "reads past its buffer view");
  checkRejected(triangleGltf("absurd", ok, "99999999999"), "count");
  const float nan[9] = {0, 0, 0, 1, 0, 0, 0, NAN, 0};
  checkRejected(triangleGltf("nan", nan), "not finite");
  checkRejected(triangleGltf("buffer", ok, "3", "5"), "buffer");
  checkRejected(triangleGltf("index", ok, "3", "0", R"([{"name":"skin","mesh":0}])", idx),
                "index 7 is past the 3 vertices");
  checkRejected(
      triangleGltf("cycle", ok, "3", "0",
                   R"([{"name":"skin","mesh":0,"children":[1]},{"name":"x","children":[0]}])"),
      "reached twice");
  const std::string junk = (std::filesystem::temp_directory_path() / "toonface-junk.glb").string();
  std::ofstream(junk) << "glTF\x02\x00\x00\x00 this is not a binary glTF";
  checkRejected(junk, "not a readable glTF file");
  auto missing = loadFace("/no/such/face.glb");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().text().find("/no/such/face.glb") == 0);
}

TEST_CASE("checkFace: a face without feature points says what to add") {
  Face f = test::bundledFaces()[0].face;
  f.points.present.reset(static_cast<size_t>(*fap::featurePointIndex({2, 1})));
  const FaceReport r = checkFace(f);
  CHECK_FALSE(r.animatable());
  REQUIRE_FALSE(r.problems.empty());
  CHECK(r.problems[0].find("fp.2.1") != std::string::npos);
}

TEST_CASE("editedFace refuses a move that is not finite or longer than the face") {
  const Face& face = test::bundledFaces()[0].face;
  for (const glm::vec3 offset : {glm::vec3(1e30f, 0, 0), glm::vec3(0, NAN, 0),
                                 glm::vec3(0, 0, INFINITY), glm::vec3(2.0f, 0, 0)}) {
    const PointMove moves[] = {{{4, 3}, offset}};
    auto edited = editedFace(face, moves);
    REQUIRE_FALSE(edited.ok());
    INFO(edited.error().text());
    CHECK(edited.error().message.find("fp.4.3") != std::string::npos);
  }
  const PointMove small[] = {{{4, 3}, glm::vec3(0, 0.01f, 0)}};
  CHECK(editedFace(face, small).ok());
}

TEST_CASE("editedFace: moving a feature point makes a new face that loads, checks and animates") {
  const Face& face = test::bundledFaces()[0].face;
  const PointMove moves[] = {{{4, 3}, glm::vec3(0, 0.004f, 0)}, {{8, 3}, glm::vec3(0.002f, 0, 0)}};
  auto edited = editedFace(face, moves);
  REQUIRE(edited.ok());
  const size_t brow = test::objectOf(face, ObjectKind::brow_l);
  const glm::vec3 fp = pointPosition(face, {4, 3});
  size_t at = 0;
  for (size_t i = 0; i < face.objects[brow].positions.size(); ++i) {
    if (glm::length(face.objects[brow].positions[i] - fp) <
        glm::length(face.objects[brow].positions[at] - fp))
      at = i;
  }
  CHECK(glm::length(edited.value().objects[brow].positions[at] - fp - glm::vec3(0, 0.004f, 0)) <
        1e-6f);
  CHECK(glm::length(pointPosition(edited.value(), {4, 3}) - fp - glm::vec3(0, 0.004f, 0)) < 1e-7f);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("toonface-edit-" + std::to_string(getpid()) + ".glb"))
                               .string();
  REQUIRE(saveFace(path, edited.value()).ok());
  auto back = loadFace(path);
  REQUIRE(back.ok());
  CHECK(checkFace(back.value()).animatable());
  auto rig = buildRig(back.value());
  REQUIRE(rig.ok());
  Pose pose = restPose(rig.value());
  deform(rig.value(), test::frameWith({{fap::Fap::open_jaw, 400}}), pose);
  CHECK(pose.positions[0] != rig.value().objects[0].rest);
  std::filesystem::remove(path);
}

namespace {

namespace fs = std::filesystem;

// A fresh folder for one test, removed at its end.
struct FaceDir {
  fs::path path;
  explicit FaceDir(const std::string& name)
      : path(fs::temp_directory_path() / ("toonface-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~FaceDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

// A one-triangle .gltf in `dir` whose buffer is the file `buffer_uri` names (36 bytes of
// positions and 12 of indices) and, unless empty, with an image at `image_uri`.
std::string externalGltf(const FaceDir& dir, const std::string& buffer_uri,
                         const std::string& image_uri = "") {
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint32_t idx[3] = {0, 1, 2};
  std::string bin(reinterpret_cast<const char*>(xyz), sizeof xyz);
  bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
  std::ofstream(dir / "tri.bin", std::ios::binary) << bin;
  const std::string path = dir / "face.gltf";
  std::ofstream out(path);
  out << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,)"
      << R"("nodes":[{"name":"skin","mesh":0}],)"
      << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      << R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},)"
      << R"({"bufferView":1,"componentType":5125,"count":3,"type":"SCALAR"}],)"
      << R"("bufferViews":[{"buffer":0,"byteLength":36},)"
      << R"({"buffer":0,"byteOffset":36,"byteLength":12}],)"
      << R"("buffers":[{"byteLength":48,"uri":")" << buffer_uri << R"("}])";
  if (!image_uri.empty()) {
    out << R"(,"images":[{"name":"skin.png","uri":")" << image_uri << R"("}],)"
        << R"("textures":[{"source":0}])";
  }
  out << "}";
  return path;
}

void checkRefused(const std::string& path, const std::string& fragment) {
  auto f = loadFace(path);
  REQUIRE_FALSE(f.ok());
  INFO(f.error().text());
  CHECK(f.error().text().find(path) == 0);
  CHECK(f.error().text().find(fragment) != std::string::npos);
  CHECK(f.error().text().find('\n') == std::string::npos);
}

// A face of `depth` nested nodes, each the only child of the one before.
std::string nestedNodes(int depth) {
  std::string nodes = "[";
  for (int i = 0; i < depth; ++i) {
    if (i > 0) nodes += ",";
    nodes += R"({"name":"n)" + std::to_string(i) + "\"";
    if (i + 1 < depth) nodes += R"(,"children":[)" + std::to_string(i + 1) + "]";
    nodes += "}";
  }
  return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":)" + nodes + "]}";
}

}  // namespace

TEST_CASE("loadFace: buffers and images in the face's folder and below it load") {
  FaceDir dir("uri-ok");
  fs::create_directories(dir.path / "textures");
  std::ofstream(dir / "textures/skin.png", std::ios::binary) << "\x89PNG not really";
  auto f = loadFace(externalGltf(dir, "tri.bin", "textures/skin.png"));
  REQUIRE(f.ok());
  CHECK(f.value().objects.at(0).positions.size() == 3);
  REQUIRE(f.value().images.size() == 1);
  CHECK(f.value().images[0].bytes.size() == 15);
}

TEST_CASE("loadFace refuses a folder, a FIFO and a huge file where the face should be") {
  FaceDir dir("face-kind");
  fs::create_directories(dir.path / "x.glb");
  checkRefused(dir / "x.glb", "is a folder");
  REQUIRE(::mkfifo((dir / "fifo.gltf").c_str(), 0600) == 0);
  checkRefused(dir / "fifo.gltf", "FIFO");  // would wait for a writer
  std::ofstream(dir / "huge.glb");
  fs::resize_file(dir.path / "huge.glb", 1ull << 40);  // sparse: a terabyte on paper
  checkRefused(dir / "huge.glb", "1099511627776 bytes; at most");
}

TEST_CASE("loadFace: a buffer URI resolves only to a regular file inside the face's folder") {
  FaceDir dir("uri-buffer");
  fs::create_directories(dir.path / "sub");
  std::ofstream(dir.path.parent_path() / ("toonface-outside-" + std::to_string(getpid())))
      << std::string(48, 'x');
  fs::create_symlink("/etc/passwd", dir.path / "passwd.bin");
  REQUIRE(::mkfifo((dir / "fifo.bin").c_str(), 0600) == 0);
  std::ofstream(dir / "huge.bin");
  fs::resize_file(dir.path / "huge.bin", 1ull << 40);
  struct Case {
    std::string uri, fragment;
  };
  for (const Case& c :
       {Case{"/etc/passwd", "absolute"},
        Case{"../toonface-outside-" + std::to_string(getpid()), "'..'"},
        Case{"%2e%2e/toonface-outside-" + std::to_string(getpid()), "'..'"},
        Case{"passwd.bin", "leads out"}, Case{"sub", "folder"}, Case{"fifo.bin", "FIFO"},
        Case{"huge.bin", "1099511627776 bytes"}, Case{"missing.bin", "No such file"}}) {
    INFO(c.uri);
    checkRefused(externalGltf(dir, c.uri), "buffer URI '");
    checkRefused(externalGltf(dir, c.uri), c.fragment);
  }
  fs::remove(dir.path.parent_path() / ("toonface-outside-" + std::to_string(getpid())));
}

TEST_CASE("loadFace: an image URI outside the face's folder is refused, so no save embeds it") {
  FaceDir dir("uri-image");
  fs::create_symlink("/etc/passwd", dir.path / "skin.png");
  for (const std::string uri : {"/etc/passwd", "../../../../../../etc/passwd", "skin.png"}) {
    INFO(uri);
    const std::string path = externalGltf(dir, "tri.bin", uri);
    checkRefused(path, "image 0 'skin.png' URI '" + uri + "'");
  }
}

TEST_CASE("loadFace refuses nodes nested deeper than 256, naming the node, without recursing on") {
  FaceDir dir("deep-nodes");
  std::ofstream(dir / "deep.gltf") << nestedNodes(6000);
  checkRefused(dir / "deep.gltf", "node 256 'n256': is nested 257 levels deep");
  std::ofstream(dir / "ok.gltf") << nestedNodes(256);
  auto ok = loadFace(dir / "ok.gltf");
  REQUIRE(ok.ok());
  CHECK(ok.value().nodes.size() == 256);
}

TEST_CASE("loadFace and parseFace refuse JSON nested too deeply before tinygltf parses it") {
  FaceDir dir("deep-json");
  const std::string deep = std::string(30000, '[') + std::string(30000, ']');
  // Brackets inside strings, escaped quotes included, do not count.
  const std::string text =
      std::string(R"({"asset":{"version":"2.0","extras":{"s":"[[[\"[[[{{{"}},)") + "\n" +
      R"( "scenes":[{"nodes":[]}],"extras":)" + deep + "}";
  std::ofstream(dir / "deep.gltf") << text;
  auto f = loadFace(dir / "deep.gltf");
  REQUIRE_FALSE(f.ok());
  INFO(f.error().text());
  CHECK(f.error().line == 2);
  CHECK(f.error().column == 35 + 63);  // the root object is level 1, extras' first '[' level 2
  CHECK(f.error().message.find("more than 64 levels deep") != std::string::npos);
  auto mem = parseFace(text, "mem.gltf");
  REQUIRE_FALSE(mem.ok());
  CHECK(mem.error().message.find("levels deep") != std::string::npos);
  // The same JSON as a .glb's first chunk.
  std::string json = text;
  while (json.size() % 4 != 0)
    json += ' ';
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const std::string glb = "glTF" + u32(2) + u32(static_cast<uint32_t>(20 + json.size())) +
                          u32(static_cast<uint32_t>(json.size())) + "JSON" + json;
  std::ofstream(dir / "deep.glb", std::ios::binary) << glb;
  checkRefused(dir / "deep.glb", "of the JSON chunk");
  CHECK_FALSE(parseFace(glb, "mem.glb").ok());
  // 64 levels are fine (tinygltf then reads the file as usual).
  const std::string fine = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[]}],"extras":)" +
                           std::string(62, '[') + std::string(62, ']') + "}";
  auto shallow = parseFace(fine, "fine.gltf");
  CHECK((shallow.ok() || shallow.error().message.find("levels deep") == std::string::npos));
}

TEST_CASE("parseFace reads no external file at all") {
  FaceDir dir("mem-uri");
  const std::string path = externalGltf(dir, "tri.bin");
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto f = parseFace(text, "mem.gltf");
  REQUIRE_FALSE(f.ok());
  CHECK(f.error().message.find("buffer URI 'tri.bin': external files are not read") !=
        std::string::npos);
}
