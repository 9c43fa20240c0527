// The bundled viseme and emotion FAP sets, and the reader's rejections.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/expression_sets.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "toon/fap/expression_lines.h"

using namespace toon;

TEST_CASE(
    "sets: the bundled generic sets hold every viseme and expression, sil and neutral at rest") {
  auto sets = fap::readExpressionSets(std::string(TOON_SOURCE_DIR) + "/expressions/sets/generic");
  REQUIRE_MESSAGE(sets.ok(), (sets.ok() ? "" : sets.error().text()));
  CHECK(fap::isNeutral(sets.value().visemes[0]));
  CHECK(fap::isNeutral(sets.value().emotions[0]));
  for (size_t v = 1; v < fap::kVisemeCount; ++v) {
    INFO("viseme " << v);
    CHECK_FALSE(fap::isNeutral(sets.value().visemes[v]));
    CHECK(sets.value().visemes[v] != sets.value().visemes[v - 1]);
  }
  // aa opens the jaw widest; PP opens it not at all
  const auto jaw = [&](fap::Viseme v) {
    return fap::value(sets.value().visemes[static_cast<size_t>(v)], fap::Fap::open_jaw);
  };
  for (size_t v = 1; v < fap::kVisemeCount; ++v)
    CHECK(jaw(static_cast<fap::Viseme>(v)) <= jaw(fap::Viseme::aa));
  CHECK(jaw(fap::Viseme::PP) == 0);
  // joy raises the mouth corners, sadness lowers them
  CHECK(fap::value(sets.value().emotions[1], fap::Fap::raise_l_cornerlip) > 0);
  CHECK(fap::value(sets.value().emotions[2], fap::Fap::raise_l_cornerlip) < 0);
}

TEST_CASE("sets: a missing file or label is named") {
  const auto dir = std::filesystem::temp_directory_path() / "toon_sets_test";
  std::filesystem::create_directories(dir);
  CHECK(fap::readExpressionSets((dir / "none").string()).error().file ==
        (dir / "none" / "visemes.expr").string());
  std::vector<fap::ExpressionLine> lines(15);
  for (size_t i = 0; i < 15; ++i)
    lines[i].label = std::string(fap::visemeTable()[i].name);
  lines[7].label = "SZ";
  REQUIRE(fap::writeExpressionLines((dir / "visemes.expr").string(), lines).ok());
  auto r = fap::readExpressionSets(dir.string());
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message == "no line labelled 'SS'");
  std::filesystem::remove_all(dir);
}
