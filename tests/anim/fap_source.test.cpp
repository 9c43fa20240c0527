// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/anim/fap_source.h"

#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "toon/fap/expression_lines.h"
#include "toon/fap/fap_file.h"

using namespace toon;
using anim::FapSourceFormat;

namespace {

// One expression line: 68 values, FAP 3 (open_jaw) at `jaw`, the rest 0.
std::string exprLine(int jaw, const std::string& label = "") {
  std::string line;
  for (int i = 0; i < 68; ++i)
    line += (i == 0 ? "" : " ") + std::to_string(i == 2 ? jaw : 0);
  return line + (label.empty() ? "" : "  # " + label) + "\n";
}

// A two-frame stream at 12.5 fps, named "two".
fap::Stream twoFrames() {
  fap::Stream s;
  s.name = "two";
  s.fps = 12.5;
  for (int32_t jaw : {100, 300}) {
    fap::Frame f;
    f.mask.set();
    f.values[2] = jaw;
    s.frames.push_back(f);
  }
  return s;
}

namespace fs = std::filesystem;

// A fresh folder for this test run.
fs::path freshFolder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("toonface-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("fapSourceFormat: the extension names the format, and - or other names are unknown") {
  CHECK(anim::fapSourceFormat("a/joy.fap") == FapSourceFormat::fap);
  CHECK(anim::fapSourceFormat("visemes.expr") == FapSourceFormat::expression_lines);
  CHECK(anim::fapSourceFormat("wave.anim") == FapSourceFormat::animation);
  CHECK(anim::fapSourceFormat("-") == FapSourceFormat::unknown);
  CHECK(anim::fapSourceFormat("joy.fap.txt") == FapSourceFormat::unknown);
  CHECK(anim::fapSourceFormat("anim") == FapSourceFormat::unknown);
}

TEST_CASE("sniffedFormat: 68 words on the first line that says anything are expression lines") {
  CHECK(anim::sniffedFormat(exprLine(5)) == FapSourceFormat::expression_lines);
  CHECK(anim::sniffedFormat("# a comment\n\n  \n" + exprLine(5)) ==
        FapSourceFormat::expression_lines);
  CHECK(anim::sniffedFormat(fap::fapText(twoFrames())) == FapSourceFormat::fap);
  CHECK(anim::sniffedFormat("") == FapSourceFormat::fap);
}

TEST_CASE("parseFapStream: .fap text at its own rate, expression lines at the rate asked") {
  auto f = anim::parseFapStream(fap::fapText(twoFrames()), "two.fap", 25.0);
  REQUIRE(f.ok());
  CHECK(f.value().format == FapSourceFormat::fap);
  CHECK(f.value().stream.fps == 12.5);
  REQUIRE(f.value().stream.frames.size() == 2);
  CHECK(f.value().stream.frames[1].values[2] == 300);

  auto e = anim::parseFapStream(exprLine(10) + exprLine(20), "<stdin>", 10.0);
  REQUIRE(e.ok());
  CHECK(e.value().format == FapSourceFormat::expression_lines);
  CHECK(e.value().stream.fps == 10.0);
  REQUIRE(e.value().stream.frames.size() == 2);
  CHECK(e.value().stream.frames[1].values[2] == 20);
}

TEST_CASE("parseFapStream: a bad line is refused with its name, line and column") {
  // Expression lines: the second line's 68th value is not a number.
  std::string bad = exprLine(10) + exprLine(20);
  bad.replace(bad.rfind(" 0"), 2, " x");
  auto e = anim::parseFapStream(bad, "<stdin>");
  REQUIRE(!e.ok());
  CHECK(e.error().file == "<stdin>");
  CHECK(e.error().line == 2);
  CHECK(e.error().column > 1);
  // .fap: a header whose frame rate is not a number.
  auto f = anim::parseFapStream("2.1 name fast 2\n", "<stdin>");
  REQUIRE(!f.ok());
  CHECK(f.error().file == "<stdin>");
  CHECK(f.error().line == 1);
}

TEST_CASE("readFapSource: a .anim plays its keys, one expression is held, several are a stream") {
  const fs::path dir = freshFolder("fap-source");
  std::ofstream(dir / "one.expr") << exprLine(400, "open");
  std::ofstream(dir / "two.expr") << exprLine(100) << exprLine(200);
  std::ofstream(dir / "wave.anim") << "duration 2\nkey 0 one.expr\nkey 1 one.expr\n";
  REQUIRE(fap::writeFap((dir / "two.fap").string(), twoFrames()).ok());

  auto a = anim::readFapSource((dir / "wave.anim").string(), 25.0);
  REQUIRE(a.ok());
  CHECK(a.value().format == FapSourceFormat::animation);
  REQUIRE(std::holds_alternative<anim::Animation>(a.value().source));
  CHECK(std::get<anim::Animation>(a.value().source).duration == 2.0);

  auto one = anim::readFapSource((dir / "one.expr").string(), 25.0);
  REQUIRE(one.ok());
  CHECK(one.value().format == FapSourceFormat::expression_lines);
  REQUIRE(std::holds_alternative<fap::Frame>(one.value().source));
  CHECK(std::get<fap::Frame>(one.value().source).values[2] == 400);

  auto two = anim::readFapSource((dir / "two.expr").string(), 5.0);
  REQUIRE(two.ok());
  REQUIRE(std::holds_alternative<fap::Stream>(two.value().source));
  CHECK(std::get<fap::Stream>(two.value().source).fps == 5.0);
  CHECK(std::get<fap::Stream>(two.value().source).frames.size() == 2);

  auto stream = anim::readFapSource((dir / "two.fap").string(), 5.0);
  REQUIRE(stream.ok());
  CHECK(stream.value().format == FapSourceFormat::fap);
  REQUIRE(std::holds_alternative<fap::Stream>(stream.value().source));
  CHECK(std::get<fap::Stream>(stream.value().source).fps == 12.5);
  fs::remove_all(dir);
}

TEST_CASE("readFapSource: other names, a bad .anim and a folder are refused") {
  const fs::path dir = freshFolder("fap-source-bad");
  std::ofstream(dir / "bad.anim") << "duration 2\nkey 0 missing.expr\n";
  fs::create_directories(dir / "folder.fap");
  std::ofstream(dir / "joy.txt") << exprLine(1);

  auto other = anim::readFapSource((dir / "joy.txt").string());
  REQUIRE(!other.ok());
  CHECK(other.error().message.find("unknown format") != std::string::npos);
  auto bad = anim::readFapSource((dir / "bad.anim").string());
  REQUIRE(!bad.ok());
  CHECK(bad.error().line == 2);
  CHECK(!anim::readFapSource((dir / "folder.fap").string()).ok());
  // A stream reader (fap info, check, convert) reads no animation.
  auto stream = anim::readFapStream((dir / "bad.anim").string());
  REQUIRE(!stream.ok());
  CHECK(stream.error().message.find("unknown format") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("writeFapStream: writes each stream format, and refuses the others") {
  const fs::path dir = freshFolder("fap-source-write");
  const fap::Stream s = twoFrames();
  REQUIRE(anim::writeFapStream((dir / "a.fap").string(), FapSourceFormat::fap, s).ok());
  REQUIRE(
      anim::writeFapStream((dir / "a.expr").string(), FapSourceFormat::expression_lines, s).ok());
  auto f = anim::readFapStream((dir / "a.fap").string());
  REQUIRE(f.ok());
  CHECK(f.value().stream.frames.size() == 2);
  auto e = anim::readFapStream((dir / "a.expr").string());
  REQUIRE(e.ok());
  REQUIRE(e.value().stream.frames.size() == 2);
  CHECK(e.value().stream.frames[1].values[2] == 300);
  CHECK(!anim::writeFapStream((dir / "a.anim").string(), FapSourceFormat::animation, s).ok());
  CHECK(!fs::exists(dir / "a.anim"));
  fs::remove_all(dir);
}
