// The editor's document and operations, without a window.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/editor.h"

#include <doctest/doctest.h>

using namespace toon;

namespace {

app::Editor open() {
  auto e = app::Editor::open(std::string(TOON_SOURCE_DIR) + "/faces/models/pip.glb",
                             std::string(TOON_SOURCE_DIR) + "/expressions/sets/pip");
  REQUIRE_MESSAGE(e.ok(), (e.ok() ? "" : e.error().text()));
  return std::move(e.value());
}

}  // namespace

TEST_CASE("editor: an object's sliders are the FAPs of its feature points, with sensible ranges") {
  app::Editor e = open();
  REQUIRE(e.editableObjects().size() >= 10);
  bool found_jaw = false;
  for (int o : e.editableObjects()) {
    for (const app::FapSlider& s : e.slidersOf(o)) {
      CHECK(s.hi > 0);
      if (fap::fapInfo(s.fap).direction == fap::Direction::unidirectional) CHECK(s.lo == 0);
      found_jaw = found_jaw || s.fap == fap::Fap::open_jaw;
    }
  }
  CHECK(found_jaw);
}

TEST_CASE("editor: undo and redo walk back and forth through edits, and unsaved tracks each part") {
  app::Editor e = open();
  CHECK(e.unsaved().empty());
  e.checkpoint();
  e.setFap(fap::Fap::open_jaw, 300);
  REQUIRE(e.applyLibrary("joy", 0.5f, true).ok());
  const fap::Frame both = e.expression();
  CHECK(fap::value(both, fap::Fap::open_jaw) > 300);
  CHECK(e.unsaved() == std::vector<std::string>{"expression"});
  REQUIRE(e.undo());  // the blend
  CHECK(fap::value(e.expression(), fap::Fap::open_jaw) == 300);
  REQUIRE(e.undo());  // the slider
  CHECK(fap::isNeutral(e.expression()));
  CHECK_FALSE(e.undo());
  REQUIRE(e.redo());
  REQUIRE(e.redo());
  CHECK(e.expression() == both);
  CHECK_FALSE(e.applyLibrary("zz", 1.0f, false).ok());
}

TEST_CASE("editor: keys stay in order, a key at the same time is replaced, deletes undo") {
  app::Editor e = open();
  e.setFap(fap::Fap::open_jaw, 100);
  e.addKey(0.5);
  e.setFap(fap::Fap::open_jaw, 200);
  e.addKey(0.0);
  e.addKey(1.0);
  e.setFap(fap::Fap::open_jaw, 300);
  e.addKey(0.5);  // replaces
  REQUIRE(e.animation().keys.size() == 3);
  CHECK(e.animation().keys[1].t == 0.5);
  CHECK(fap::value(e.animation().keys[1].frame, fap::Fap::open_jaw) == 300);
  e.moveKey(1, 2.0);  // clamped below its right neighbour
  CHECK(e.animation().keys[1].t < 1.0);
  CHECK(e.animation().keys[1].t > 0.9);
  e.deleteKey(0);
  CHECK(e.animation().keys.size() == 2);
  REQUIRE(e.undo());
  CHECK(e.animation().keys.size() == 3);
}

TEST_CASE("editor: moving a feature point makes a new face whose FAPU follow") {
  app::Editor e = open();
  const double mw0 = e.scene().rig.units.mw0;
  const int version = e.faceVersion();
  e.checkpoint();
  REQUIRE(e.movePoint({8, 3}, glm::vec3(0.004f, 0, 0)).ok());  // the left outer lip corner out
  CHECK(e.faceVersion() > version);
  CHECK(e.scene().rig.units.mw0 == doctest::Approx(mw0 + 0.004).epsilon(1e-3));
  CHECK(e.unsaved() == std::vector<std::string>{"face"});
  REQUIRE(e.undo());
  CHECK(e.scene().rig.units.mw0 == doctest::Approx(mw0));
  CHECK_FALSE(e.movePoint({0, 0}, glm::vec3(0.0f)).ok());
}
