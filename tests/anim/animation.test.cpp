// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/anim/animation.h"

#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../bundled_faces.h"
#include "toon/anim/clock.h"
#include "toon/face/deform.h"
#include "toon/face/gltf_io.h"
#include "toon/fap/fap_file.h"

using namespace toon;
using anim::Animation;
using anim::Interpolation;
using fap::Fap;

namespace {

fap::Frame with(int32_t jaw, int32_t brow) {
  fap::Frame f;
  f.mask.set();
  f.values[fap::fapIndex(Fap::open_jaw)] = jaw;
  f.values[fap::fapIndex(Fap::raise_l_i_eyebrow)] = brow;
  return f;
}

Animation threeKeys(Interpolation i) {
  Animation a;
  a.duration = 2.0;
  a.interpolation = i;
  a.keys = {{0.0, with(0, 0), ""}, {0.5, with(400, 100), ""}, {1.0, with(100, 100), ""}};
  return a;
}

int32_t jawAt(const Animation& a, double s) {
  return fap::value(anim::sample(a, s), Fap::open_jaw);
}

base::Result<std::vector<fap::ExpressionLine>> lines(const std::string& path) {
  if (path != "faces.expr") return base::Error{path, 0, 0, "no such file"};
  std::string z;
  for (int i = 0; i < 68; ++i)
    z += (i ? " 0" : "0");
  std::string smile = z;
  smile.replace(4, 1, "7");  // open_jaw 7
  return fap::parseExpressionLines(z + "  # neutral\n" + smile + "  # smile\n", path);
}

}  // namespace

TEST_CASE("sample: keys are hit exactly at their times, linear and smooth") {
  for (Interpolation i : {Interpolation::linear, Interpolation::smooth}) {
    const Animation a = threeKeys(i);
    CHECK(jawAt(a, 0.0) == 0);
    CHECK(jawAt(a, 1.0) == 400);
    CHECK(jawAt(a, 2.0) == 100);
    CHECK(jawAt(a, -5.0) == 0);    // before the start: the first key
    CHECK(jawAt(a, 50.0) == 100);  // after the end: the last
  }
}

TEST_CASE("sample: linear midpoints lie halfway") {
  const Animation a = threeKeys(Interpolation::linear);
  CHECK(jawAt(a, 0.5) == 200);
  CHECK(jawAt(a, 1.5) == 250);
}

TEST_CASE("sample: smooth never leaves the keys' range and is monotone between monotone keys") {
  const Animation a = threeKeys(Interpolation::smooth);
  int previous = -1;
  for (int k = 0; k <= 1000; ++k) {
    const double s = 2.0 * k / 1000;
    const int v = jawAt(a, s);
    CHECK(v >= 0);
    CHECK(v <= 400);
    if (s <= 1.0) {
      CHECK(v >= previous);  // rising to the middle key
      previous = v;
    }
    const int brow = fap::value(anim::sample(a, s), Fap::raise_l_i_eyebrow);
    CHECK(brow <= 100);  // a flat stretch after the middle key stays flat: no overshoot
    if (s >= 1.0) CHECK(brow == 100);
  }
  CHECK(jawAt(a, 0.5) != 200);  // smooth is not linear
}

TEST_CASE("sample: a .fap stream interpolates between frames and holds unsent FAPs") {
  std::string mask3, mask4;
  for (int i = 1; i <= 68; ++i) {
    mask3 += (i > 1 ? " " : "") + std::string(i == 3 ? "1" : "0");
    mask4 += (i > 1 ? " " : "") + std::string(i == 4 ? "1" : "0");
  }
  auto s = fap::parseFap("2.1 t 10 3\n" + mask3 + "\n0 100\n" + mask4 + "\n1 50\n" + mask3 +
                         "\n2 300\n");
  REQUIRE(s.ok());
  auto jaw = [&](double t) { return fap::value(anim::sample(s.value(), t), Fap::open_jaw); };
  auto lip = [&](double t) { return fap::value(anim::sample(s.value(), t), Fap::lower_t_midlip); };
  CHECK(jaw(0.0) == 100);
  CHECK(jaw(0.1) == 100);   // unsent in frame 1: held
  CHECK(jaw(0.15) == 200);  // between frame 1 (100) and frame 2 (300)
  CHECK(lip(0.05) == 25);   // 0 → 50
  CHECK(lip(0.2) == 50);    // held after
  CHECK(jaw(9.0) == 300);   // after the end
}

TEST_CASE("animationText: an animation round-trips through its file, inline and by reference") {
  Animation a = threeKeys(Interpolation::smooth);
  a.keys[1].frame.viseme = {10, 1, 20, false};
  auto again = anim::parseAnimation(anim::animationText(a), "x.anim", lines);
  REQUIRE_MESSAGE(again.ok(), (again.ok() ? "" : again.error().text()));
  CHECK(again.value() == a);
  auto ref = anim::parseAnimation("duration 1.5\nkey 0 faces.expr\nkey 1 faces.expr#smile\n",
                                  "r.anim", lines);
  REQUIRE(ref.ok());
  CHECK(ref.value().keys[1].source == "faces.expr#smile");
  CHECK(fap::value(ref.value().keys[1].frame, Fap::open_jaw) == 7);
  auto ref2 = anim::parseAnimation(anim::animationText(ref.value()), "r.anim", lines);
  REQUIRE(ref2.ok());
  CHECK(ref2.value() == ref.value());
}

TEST_CASE("parseAnimation rejects bad input at its line and column") {
  struct Case {
    const char* text;
    int line, column;
    const char* fragment;
  };
  const Case cases[] = {
      {"key 0 faces.expr\n", 1, 1, "no 'duration"},
      {"duration 1\n", 1, 1, "no keys"},
      {"duration 0\nkey 0 faces.expr\n", 1, 10, "above 0"},
      {"duration 1\nkey 1.5 faces.expr\n", 2, 5, "from 0 to 1"},
      {"duration 1\nkey 0.5 faces.expr\nkey 0.5 faces.expr\n", 3, 5, "must increase"},
      {"duration 1\nwobble 3\n", 2, 1, "expected duration, interpolation or key"},
      {"duration 1\nkey 0 missing.expr\n", 2, 7, "cannot read missing.expr"},
      {"duration 1\nkey 0 faces.expr#frown\n", 2, 7, "no line labelled 'frown'"},
      {"duration 1\ninterpolation bouncy\n", 2, 15, "linear"},
      {"duration 1\nkey 0 = 1 2 3\n", 2, 14, "expected 68 values"},
      {"duration 1000000\nkey 0 faces.expr\n", 1, 10, "at most 3600"},
      {"duration 3600.5\nkey 0 faces.expr\n", 1, 10, "at most 3600"},
  };
  for (const Case& c : cases) {
    INFO(std::string(c.text));
    auto r = anim::parseAnimation(c.text, "bad.anim", lines);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().line == c.line);
    CHECK(r.error().column == c.column);
    CHECK(r.error().message.find(c.fragment) != std::string::npos);
  }
}

TEST_CASE("parseAnimation: at most 10000 keys") {
  std::string text = "duration 10\n";
  for (int k = 0; k <= 10000; ++k)
    text += "key " + std::to_string(k / 10001.0) + " faces.expr\n";
  auto r = anim::parseAnimation(text, "many.anim", lines);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().line == 10002);
  CHECK(r.error().message.find("more than 10000 keys") != std::string::npos);
}

TEST_CASE("parseAnimation reads each expression file once, however many keys name it") {
  int reads = 0;
  auto counting = [&](const std::string& path) {
    ++reads;
    return lines(path);
  };
  auto r = anim::parseAnimation(
      "duration 2\nkey 0 faces.expr#neutral\nkey 0.3 faces.expr#smile\nkey 0.6 faces.expr\n"
      "key 1 faces.expr#smile\n",
      "four.anim", counting);
  REQUIRE(r.ok());
  CHECK(r.value().keys.size() == 4);
  CHECK(reads == 1);
}

TEST_CASE(
    "readAnimation: keys name only regular files in the .anim's folder, and errors show "
    "nothing of files outside it") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("toonface-anim-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  std::string zeros;
  for (int i = 0; i < 68; ++i)
    zeros += (i ? " 0" : "0");
  std::ofstream(dir / "sub" / "ok.expr") << zeros << "  # neutral\n";
  std::ofstream(dir / "secret.expr") << "SECRET-BYTES 1 2 3\n";
  fs::create_symlink("../secret.expr", dir / "sub" / "link.expr");
  fs::create_symlink("/etc/passwd", dir / "sub" / "passwd.expr");
  fs::create_symlink("/dev/zero", dir / "sub" / "zero.expr");
  fs::create_directories(dir / "sub" / "folder.expr");
  REQUIRE(::mkfifo((dir / "sub" / "fifo.expr").c_str(), 0600) == 0);
  auto write = [&](const std::string& key) {
    const std::string path = (dir / "sub" / "a.anim").string();
    std::ofstream(path) << "duration 1\nkey 0 " << key << "\n";
    return anim::readAnimation(path);
  };
  REQUIRE(write("ok.expr").ok());
  struct Case {
    const char* key;
    const char* fragment;
  };
  for (const Case& c : {Case{"/etc/passwd", "absolute"}, Case{"/etc/shadow", "absolute"},
                        Case{"../secret.expr", "'..'"}, Case{"link.expr", "leads out"},
                        Case{"passwd.expr", "leads out"}, Case{"zero.expr", "leads out"},
                        Case{"folder.expr", "folder"}, Case{"fifo.expr", "FIFO"}}) {
    INFO(c.key);
    auto r = write(c.key);
    REQUIRE_FALSE(r.ok());
    INFO(r.error().text());
    CHECK(r.error().line == 2);
    CHECK(r.error().column == 7);
    CHECK(r.error().message.find(c.fragment) != std::string::npos);
    CHECK(r.error().message.find("SECRET") == std::string::npos);
    CHECK(r.error().message.find("root") == std::string::npos);
  }
  // The .anim itself: a folder or a FIFO is refused at once.
  CHECK_FALSE(anim::readAnimation((dir / "sub" / "folder.expr").string()).ok());
  CHECK_FALSE(anim::readAnimation((dir / "sub" / "fifo.expr").string()).ok());
  fs::remove_all(dir);
}

TEST_CASE("clocks: the audio clock follows consumed frames less latency and never runs back") {
  int64_t consumed = 0;
  int64_t latency = 2205;
  anim::AudioClock clock([&] { return consumed; }, [&] { return latency; }, 22050.0);
  CHECK(clock.now() == 0.0);
  consumed = 22050 + 2205;
  CHECK(clock.now() == doctest::Approx(1.0));
  latency = 4410;  // the device reports more latency: time does not go back
  CHECK(clock.now() == doctest::Approx(1.0));
  anim::WallClock wall;
  const double t0 = wall.now();
  CHECK(wall.now() >= t0);
}

TEST_CASE("sample: the Xface samples move both bundled faces visibly") {
  auto joy = fap::readFap(std::string(TOON_SHARED_DIR) + "/mpeg4-samples/xface_joy.fap");
  REQUIRE(joy.ok());
  for (const char* name : test::kBundledFaces) {
    auto f = face::loadFace(std::string(TOON_SOURCE_DIR) + "/faces/models/" + name + ".glb");
    REQUIRE(f.ok());
    auto rig = face::buildRig(f.value());
    REQUIRE(rig.ok());
    face::Pose pose = face::restPose(rig.value());
    double most = 0;
    for (double t = 0; t < fap::duration(joy.value()); t += 0.2) {
      face::deform(rig.value(), anim::sample(joy.value(), t), pose, false);
      for (size_t o = 0; o < pose.positions.size(); ++o) {
        for (size_t i = 0; i < pose.positions[o].size(); ++i) {
          most = std::max(most, static_cast<double>(glm::length(pose.positions[o][i] -
                                                                rig.value().objects[o].rest[i])));
        }
      }
    }
    INFO(name);
    CHECK(most > 0.002);  // at least 2 mm of motion somewhere on the face
  }
}

TEST_CASE("sample(TimedTrack): a stream's interpolation between frames at their own times") {
  anim::TimedTrack track;
  CHECK(fap::isNeutral(anim::sample(track, 1.0)));
  fap::Frame a, b;
  fap::setValue(a, Fap::open_jaw, 100);
  fap::setValue(a, Fap::raise_b_midlip, -7);
  a.viseme.select1 = 3;
  a.mask.set(0);
  fap::setValue(b, Fap::open_jaw, 301);
  fap::setValue(b, Fap::raise_b_midlip, 7);
  b.viseme.select1 = 9;
  b.mask.set(0);
  REQUIRE(anim::append(track, 2.0, a));
  REQUIRE(anim::append(track, 2.5, b));
  CHECK(anim::sample(track, 0.0) == track.frames[0]);
  CHECK(anim::sample(track, 9.0) == track.frames[1]);
  const fap::Frame mid = anim::sample(track, 2.25);
  CHECK(fap::value(mid, Fap::open_jaw) == 201);  // 200.5 rounds away from zero, as a stream's
  CHECK(fap::value(mid, Fap::raise_b_midlip) == 0);
  CHECK(mid.viseme.select1 == 3);  // the high-level FAPs are the earlier frame's
  // The same frames as a 2 fps stream sample alike: one interpolation for both.
  fap::Stream stream;
  stream.fps = 2.0;
  stream.frames = track.frames;
  for (double t : {0.0, 0.1, 0.25, 0.4, 0.5, 0.7})
    CHECK(anim::sample(stream, t) == anim::sample(track, 2.0 + t));
}

TEST_CASE("append(TimedTrack): unsent FAPs hold, times out of order or not finite are refused") {
  anim::TimedTrack track;
  fap::Frame first;
  fap::setValue(first, Fap::open_jaw, 400);
  fap::setValue(first, Fap::stretch_l_cornerlip, 50);
  first.viseme.select1 = 4;
  first.mask.set(0);
  REQUIRE(anim::append(track, 0.0, first));
  fap::Frame jaw;  // only open_jaw sent, and a value behind an unset mask bit that must not show
  fap::setValue(jaw, Fap::open_jaw, 100);
  jaw.values[fap::fapIndex(Fap::stretch_l_cornerlip)] = 999;
  REQUIRE(anim::append(track, 0.04, jaw));
  const fap::Frame& held = track.frames.back();
  CHECK(fap::value(held, Fap::open_jaw) == 100);
  CHECK(fap::value(held, Fap::stretch_l_cornerlip) == 50);
  CHECK(held.viseme.select1 == 4);
  CHECK(held.mask == jaw.mask);
  CHECK(anim::append(track, 0.04, jaw));  // the same time again is taken
  CHECK_FALSE(anim::append(track, 0.039, jaw));
  CHECK_FALSE(anim::append(track, std::nan(""), jaw));
  CHECK_FALSE(anim::append(track, INFINITY, jaw));
  CHECK(track.frames.size() == 3);
  // The frame before a time that samples need is kept; the ones before it go.
  anim::dropBefore(track, 0.02);
  CHECK(track.times.size() == 3);
  anim::dropBefore(track, 0.05);
  REQUIRE(track.times.size() == 1);
  CHECK(track.times[0] == 0.04);
  CHECK(fap::value(anim::sample(track, 0.05), Fap::open_jaw) == 100);
}
