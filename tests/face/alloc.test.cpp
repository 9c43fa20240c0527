// deform() and the web page's frame (toon::webface) allocate nothing: counted through the
// replaceable global operator new (not under AddressSanitizer, which owns operator new there).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <string>

#include "face_test_util.h"
#include "toon/base/bounded_file.h"
#include "toon/webface/web_face.h"

#if !defined(__SANITIZE_ADDRESS__)

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

TEST_CASE("deform: a frame allocates nothing") {
  for (const auto& lf : toon::test::bundledFaces()) {
    const long at_start = g_allocations.load();
    toon::face::Pose pose = toon::face::restPose(lf.rig);
    REQUIRE(g_allocations.load() > at_start);  // the counter counts: making a pose allocates
    toon::fap::Frame f;
    for (size_t i = 2; i < toon::fap::kFapCount; ++i)
      f.values[i] = static_cast<int32_t>(i * 11) - 300;
    f.values[22] = 20000;  // an eyeball turns
    f.values[47] = 9000;   // the head turns
    f.values[28] = 50;     // a pupil dilates
    const long before = g_allocations.load();
    for (int k = 0; k < 10; ++k)
      toon::face::deform(lf.rig, f, pose, true);
    CHECK(g_allocations.load() == before);
  }
}

TEST_CASE("WebFace: a page's frame (push, sample, deform) allocates nothing once loaded") {
  toon::webface::WebFace w;
  auto bytes = toon::base::readFileBounded(std::string(TOON_SOURCE_DIR) + "/faces/models/pip.glb",
                                           size_t{64} << 20);
  REQUIRE(bytes.ok());
  REQUIRE(w.load(bytes.value(), "pip.glb") == "");
  w.mask().fill(1);
  const long before = g_allocations.load();
  for (int k = 0; k < 200; ++k) {
    w.faps()[2] = k * 5;
    w.faps()[47] = k * 40;
    CHECK(w.pushFrame(k / 25.0).empty());
    w.sampleAt((k - 0.5) / 25.0);
  }
  w.deform();
  CHECK(g_allocations.load() == before);
}

#endif
