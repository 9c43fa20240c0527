// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/webface/web_face.h"

#include <doctest/doctest.h>

#include <string>

#include "../bundled_faces.h"
#include "toon/base/bounded_file.h"
#include "toon/face/gltf_io.h"
#include "toon/fap/expression.h"
#include "toon/fap/viseme.h"

using namespace toon;

namespace {

std::string faceBytes(const char* name) {
  auto bytes = base::readFileBounded(
      std::string(TOON_SOURCE_DIR) + "/faces/models/" + name + ".glb", size_t{64} << 20);
  REQUIRE(bytes.ok());
  return bytes.value();
}

}  // namespace

TEST_CASE("WebFace::load: every bundled face, its pose at rest and its arrays per rig object") {
  for (const char* name : test::kBundledFaces) {
    INFO(name);
    webface::WebFace w;
    CHECK_FALSE(w.loaded());
    REQUIRE(w.load(faceBytes(name), std::string(name) + ".glb") == "");
    REQUIRE(w.loaded());
    CHECK(face::poseFits(w.rig(), w.pose()));
    for (size_t o = 0; o < w.rig().objects.size(); ++o) {
      const auto& r = w.rig().objects[o];
      const auto& obj = w.face().objects[static_cast<size_t>(r.object)];
      CHECK(w.pose().positions[o] == r.rest);
      CHECK((w.uvs(o).empty() || w.uvs(o).size() == r.rest.size()));
      // The submeshes cover the triangles, in triples.
      REQUIRE(w.submeshes(o).size() % 3 == 0);
      int32_t covered = 0;
      for (size_t s = 0; s < w.submeshes(o).size(); s += 3)
        covered += w.submeshes(o)[s + 1];
      CHECK(static_cast<size_t>(covered) == obj.indices.size());
    }
  }
}

TEST_CASE("WebFace::load: bad bytes give the one-line error and keep the face loaded before") {
  webface::WebFace w;
  CHECK(w.load("not a face", "junk.glb").rfind("junk.glb: ", 0) == 0);
  CHECK_FALSE(w.loaded());
  const std::string pip = faceBytes("pip");
  REQUIRE(w.load(pip, "pip.glb") == "");
  const size_t objects = w.rig().objects.size();
  const std::string truncated = w.load(pip.substr(0, 2000), "cut.glb");
  CHECK(truncated.rfind("cut.glb: ", 0) == 0);
  CHECK(truncated.find('\n') == std::string::npos);
  const std::string huge = w.load(std::string(webface::kMaxFaceBytes + 1, 'x'), "huge.glb");
  CHECK(huge.find("at most 64 MiB") != std::string::npos);
  CHECK(w.loaded());
  CHECK(w.rig().objects.size() == objects);
}

TEST_CASE("WebFace::deform: the FAP input deforms as face::deform does the same frame") {
  webface::WebFace w;
  REQUIRE(w.load(faceBytes("pip"), "pip.glb") == "");
  w.faps().fill(0);
  w.faps()[2] = 500;   // open_jaw
  w.faps()[11] = 200;  // raise_l_cornerlip
  w.mask().fill(1);
  w.deform();
  face::Pose want = face::restPose(w.rig());
  face::deform(w.rig(), webface::frameOfValues(w.faps(), w.mask()), want);
  CHECK(w.pose().positions == want.positions);
  CHECK(w.pose().normals == want.normals);
  CHECK(w.pose().positions != face::restPose(w.rig()).positions);
}

TEST_CASE(
    "frameOfValues: FAP 1 and 2 packed as in expression lines, out of range read as neutral") {
  std::array<int32_t, fap::kFapCount> v{};
  std::array<uint8_t, fap::kFapCount> mask{};
  fap::VisemeFap aa;
  aa.select1 = 10;
  aa.select2 = 3;
  aa.blend = 20;
  fap::ExpressionFap joy;
  joy.select1 = 1;
  joy.intensity1 = 40;
  v[0] = fap::packViseme(aa);
  v[1] = fap::packExpression(joy);
  v[2] = 123;
  mask[2] = 1;
  const fap::Frame f = webface::frameOfValues(v, mask);
  CHECK(f.viseme == aa);
  CHECK(f.expression == joy);
  CHECK(f.values[0] == 0);
  CHECK(f.values[1] == 0);
  CHECK(f.values[2] == 123);
  CHECK(f.mask[2]);
  CHECK_FALSE(f.mask[3]);
  CHECK(webface::valuesOfFrame(f) == v);
  v[0] = -5;
  v[1] = 2'000'000'000;
  const fap::Frame bad = webface::frameOfValues(v, mask);
  CHECK(bad.viseme == fap::VisemeFap{});
  CHECK(bad.expression == fap::ExpressionFap{});
}

TEST_CASE("WebFace::pushFrame: a full track drops what was sampled, then refuses") {
  webface::WebFace w;
  REQUIRE(w.load(faceBytes("pip"), "pip.glb") == "");
  w.mask().fill(1);
  for (size_t k = 0; k < webface::kTrackCapacity; ++k) {
    w.faps()[2] = static_cast<int32_t>(k);
    REQUIRE(w.pushFrame(static_cast<double>(k) / 25.0) == "");
  }
  // Nothing sampled yet: every frame is still ahead, so the next is refused.
  const std::string full = w.pushFrame(1000.0);
  CHECK(full.find("full") != std::string::npos);
  CHECK(w.trackSize() == webface::kTrackCapacity);
  // Sampled at frame 100: the 100 frames before it go, and room is made.
  w.sampleAt(100.0 / 25.0);
  CHECK(w.faps()[2] == 100);
  CHECK(w.pushFrame(1000.0) == "");
  CHECK(w.trackSize() == webface::kTrackCapacity - 100 + 1);
  CHECK(w.trackEnd() == 1000.0);
  // Out of order and not finite are refused with the times.
  CHECK(w.pushFrame(999.0).find("before the track's last") != std::string::npos);
  w.clearTrack();
  CHECK(w.trackSize() == 0);
  CHECK(w.trackEnd() == -1.0);
  CHECK(w.pushFrame(0.5) == "");
}
