// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include "toon/fap/fapu.h"

using namespace toon::fap;

namespace {

void put(FeaturePoints& p, FeaturePointId id, float x, float y, float z = 0) {
  const auto i = static_cast<size_t>(*featurePointIndex(id));
  p.position[i] = {x, y, z};
  p.present.set(i);
}

// A frontal face in metres: eyes 6 cm apart, iris 1.2 cm, nose 4 cm under the eyes, mouth 2 cm
// under the nose and 5 cm wide.
FeaturePoints sampleFace() {
  FeaturePoints p;
  put(p, {3, 1}, 0.03f, 0.006f);
  put(p, {3, 3}, 0.03f, -0.006f);
  put(p, {3, 5}, 0.03f, 0.0f);
  put(p, {3, 6}, -0.03f, 0.0f);
  put(p, {9, 15}, 0.0f, -0.04f);
  put(p, {2, 2}, 0.0f, -0.06f);
  put(p, {8, 3}, 0.025f, -0.062f);
  put(p, {8, 4}, -0.025f, -0.062f);
  return p;
}

}  // namespace

TEST_CASE("fapUnits: the five distances follow the standard's definitions") {
  auto u = fapUnits(sampleFace());
  REQUIRE(u.ok());
  CHECK(u.value().irisd0 == doctest::Approx(0.012));
  CHECK(u.value().es0 == doctest::Approx(0.06));
  CHECK(u.value().ens0 == doctest::Approx(0.04));
  CHECK(u.value().mns0 == doctest::Approx(0.02));
  CHECK(u.value().mw0 == doctest::Approx(0.05));
  CHECK(unitSize(u.value(), Fapu::mns) == doctest::Approx(0.02 / 1024));
  CHECK(unitSize(u.value(), Fapu::au) == 1e-5);
  CHECK(unitSize(u.value(), Fapu::none) == 0.0);
}

TEST_CASE("fapUnits: a missing point is named") {
  FeaturePoints p = sampleFace();
  p.present.reset(static_cast<size_t>(*featurePointIndex({9, 15})));
  auto u = fapUnits(p);
  REQUIRE_FALSE(u.ok());
  CHECK(u.error().message.find("9.15") != std::string::npos);
}

TEST_CASE("fapUnits: a mirrored face (mouth corners swapped) is refused") {
  FeaturePoints p = sampleFace();
  put(p, {8, 3}, -0.025f, -0.062f);
  put(p, {8, 4}, 0.025f, -0.062f);
  auto u = fapUnits(p);
  REQUIRE_FALSE(u.ok());
  CHECK(u.error().message.find("MW0") != std::string::npos);
}

TEST_CASE("fapuName: the standard's abbreviations") {
  CHECK(fapuName(Fapu::irisd) == "IRISD");
  CHECK(fapuName(Fapu::mw) == "MW");
  CHECK(fapuName(Fapu::au) == "AU");
}
