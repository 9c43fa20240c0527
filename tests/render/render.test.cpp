// The renderer, offscreen with Mesa and no display.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/render/renderer.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "../bundled_faces.h"
#include "toon/anim/animation.h"
#include "toon/face/gltf_io.h"
#include "toon/fap/fap_file.h"
#include "toon/fap/feature_point.h"
#include "toon/render/image.h"
#include "toon/render/offscreen.h"
#include "toon/render/video.h"

using namespace toon;

namespace {

struct Scene {
  face::Face face;
  face::Rig rig;
  std::unique_ptr<render::Renderer> renderer;
};

render::OffscreenContext& context() {
  static std::unique_ptr<render::OffscreenContext> c = [] {
    auto r = render::OffscreenContext::create();
    REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().text()));
    return std::move(r.value());
  }();
  return *c;
}

Scene scene(const char* name) {
  context();
  Scene s;
  auto f = face::loadFace(std::string(TOON_SOURCE_DIR) + "/faces/models/" + name + ".glb");
  REQUIRE(f.ok());
  s.face = std::move(f.value());
  auto r = face::buildRig(s.face);
  REQUIRE(r.ok());
  s.rig = std::move(r.value());
  render::RenderOptions o;
  o.width = 320;
  o.height = 240;
  auto renderer = render::Renderer::create(s.face, s.rig, o);
  REQUIRE_MESSAGE(renderer.ok(), (renderer.ok() ? "" : renderer.error().text()));
  s.renderer = std::move(renderer.value());
  return s;
}

std::vector<uint8_t> shot(Scene& s, const fap::Frame& frame) {
  face::Pose pose = face::restPose(s.rig);
  face::deform(s.rig, frame, pose);
  s.renderer->draw(pose);
  return s.renderer->pixels();
}

bool isBackground(const std::vector<uint8_t>& px, size_t i, const render::RenderOptions& o) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(px[3 * i + static_cast<size_t>(k)] - std::lround(o.background[k] * 255.0f)) > 2)
      return false;
  }
  return true;
}

}  // namespace

TEST_CASE("render: the neutral face is drawn, centred, and the same frame twice is identical") {
  for (const char* name : test::kBundledFaces) {
    INFO(name);
    Scene s = scene(name);
    const auto& o = s.renderer->options();
    const std::vector<uint8_t> a = shot(s, fap::Frame{});
    size_t covered = 0;
    double cx = 0, cy = 0;
    for (int y = 0; y < o.height; ++y) {
      for (int x = 0; x < o.width; ++x) {
        const auto i = static_cast<size_t>(y * o.width + x);
        if (isBackground(a, i, o)) continue;
        ++covered;
        cx += x;
        cy += y;
      }
    }
    const double area = static_cast<double>(o.width * o.height);
    CHECK(static_cast<double>(covered) > 0.15 * area);
    cx /= static_cast<double>(covered);
    cy /= static_cast<double>(covered);
    CHECK(std::fabs(cx - o.width / 2.0) < 0.06 * o.width);
    CHECK(std::fabs(cy - o.height / 2.0) < 0.08 * o.height);
    CHECK(shot(s, fap::Frame{}) == a);
  }
}

TEST_CASE("render: open_jaw changes the mouth region's pixels and little else") {
  Scene s = scene("pip");
  const auto& o = s.renderer->options();
  const std::vector<uint8_t> rest = shot(s, fap::Frame{});
  fap::Frame open;
  fap::setValue(open, fap::Fap::open_jaw, 700);
  const std::vector<uint8_t> jaw = shot(s, open);
  size_t changed = 0, in_mouth = 0;
  for (int y = 0; y < o.height; ++y) {
    for (int x = 0; x < o.width; ++x) {
      const auto i = static_cast<size_t>(y * o.width + x);
      bool differs = false;
      for (int k = 0; k < 3; ++k)
        differs =
            differs || rest[3 * i + static_cast<size_t>(k)] != jaw[3 * i + static_cast<size_t>(k)];
      if (!differs) continue;
      ++changed;
      // the lower middle of the picture: below the eyes, within the cheeks
      if (y > o.height / 2 && std::abs(x - o.width / 2) < o.width / 5) ++in_mouth;
    }
  }
  CHECK(changed > 300);
  CHECK(static_cast<double>(in_mouth) > 0.85 * static_cast<double>(changed));
}

TEST_CASE("render: closed eyelids hide the pupils") {
  Scene s = scene("pip");
  const auto& o = s.renderer->options();
  auto pupil_pixels = [&](const std::vector<uint8_t>& px) {
    size_t n = 0;
    for (size_t i = 0; i < static_cast<size_t>(o.width * o.height); ++i) {
      if (px[3 * i] < 14 && px[3 * i + 1] < 14 && px[3 * i + 2] < 16)
        ++n;  // darker than the outlines
    }
    return n;
  };
  const size_t open = pupil_pixels(shot(s, fap::Frame{}));
  fap::Frame closed;
  fap::setValue(closed, fap::Fap::close_t_l_eyelid, 1024);
  fap::setValue(closed, fap::Fap::close_t_r_eyelid, 1024);
  const size_t shut = pupil_pixels(shot(s, closed));
  CHECK(open > 40);
  CHECK(shut < open / 10);
}

namespace {

// The eyeballs' pixels left showing in a picture of a face whose eye white, iris and pupil are
// drawn in colours no other part of a face has (magenta, green, blue).
struct EyeShowing {
  size_t white = 0, iris = 0, pupil = 0;
  size_t total() const { return white + iris + pupil; }
};

// The face `name` with its eyes so marked, drawn at 640x480 turned `yaw` rad.
Scene markedEyes(const char* name, float yaw) {
  context();
  Scene s;
  auto f = face::loadFace(std::string(TOON_SOURCE_DIR) + "/faces/models/" + name + ".glb");
  REQUIRE(f.ok());
  s.face = std::move(f.value());
  for (const face::Object& obj : s.face.objects) {
    if (obj.kind != face::ObjectKind::eyeball_l && obj.kind != face::ObjectKind::eyeball_r)
      continue;
    for (const face::Submesh& sub : obj.submeshes) {
      if (sub.material < 0) continue;
      face::Material& m = s.face.materials[static_cast<size_t>(sub.material)];
      m.base_color = m.name.find("pupil") != std::string::npos  ? glm::vec4(0, 0, 1, 1)
                     : m.name.find("iris") != std::string::npos ? glm::vec4(0, 1, 0, 1)
                                                                : glm::vec4(1, 0, 1, 1);
    }
  }
  auto r = face::buildRig(s.face);
  REQUIRE(r.ok());
  s.rig = std::move(r.value());
  render::RenderOptions o;
  o.width = 640;
  o.height = 480;
  o.yaw = yaw;
  auto renderer = render::Renderer::create(s.face, s.rig, o);
  REQUIRE_MESSAGE(renderer.ok(), (renderer.ok() ? "" : renderer.error().text()));
  s.renderer = std::move(renderer.value());
  return s;
}

EyeShowing eyeShowing(const std::vector<uint8_t>& px) {
  EyeShowing e;
  for (size_t i = 0; i + 2 < px.size(); i += 3) {
    const int r = px[i], g = px[i + 1], b = px[i + 2];
    if (r - g > 60 && b - g > 60) ++e.white;
    if (g - r > 60 && g - b > 60) ++e.iris;
    if (b - r > 60 && b - g > 60) ++e.pupil;
  }
  return e;
}

// A blink's frame: the upper lids at `closure`, the lower ones as the idle layer's blink moves
// them (120 for the upper lids' 1024).
fap::Frame blink(int32_t closure) {
  fap::Frame f;
  for (fap::Fap id : {fap::Fap::close_t_l_eyelid, fap::Fap::close_t_r_eyelid})
    fap::setValue(f, id, closure);
  for (fap::Fap id : {fap::Fap::close_b_l_eyelid, fap::Fap::close_b_r_eyelid})
    fap::setValue(f, id, 120 * closure / 1024);
  return f;
}

}  // namespace

TEST_CASE("render: closed lids leave no eye white, iris or pupil showing on any bundled face") {
  for (const char* name : test::kBundledFaces) {
    for (float yaw : {0.0f, 0.5f, -0.5f}) {
      INFO(std::string(name) << ", turned " << yaw << " rad");
      Scene s = markedEyes(name, yaw);
      EyeShowing last = eyeShowing(shot(s, fap::Frame{}));
      // the marked colours are there to be seen when the eyes are open
      CHECK(last.white > 200);
      CHECK(last.iris > 200);
      CHECK(last.pupil > 50);
      for (int32_t closure = 256; closure <= 1024; closure += 256) {
        const EyeShowing now = eyeShowing(shot(s, blink(closure)));
        MESSAGE(std::string(name) << " yaw " << yaw << " close_t " << closure << ": white "
                                  << now.white << ", iris " << now.iris << ", pupil " << now.pupil);
        CHECK(now.total() <= last.total());  // a blink only ever hides more of the eye
        last = now;
      }
      CHECK(last.total() == 0);
      // the upper lids alone, closed, meet the lower lids where they rest
      fap::Frame upper_only;
      fap::setValue(upper_only, fap::Fap::close_t_l_eyelid, 1024);
      fap::setValue(upper_only, fap::Fap::close_t_r_eyelid, 1024);
      CHECK(eyeShowing(shot(s, upper_only)).total() == 0);
    }
  }
}

namespace {

// Pixels (out of width × height) whose colour differs between two pictures.
size_t changedPixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i + 2 < a.size(); i += 3) {
    if (a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2]) ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("render: the Xface samples make visible motion on both bundled faces") {
  for (const char* sample : {"xface_joy.fap", "xface_test.fap"}) {
    auto stream = fap::readFap(std::string(TOON_SHARED_DIR) + "/mpeg4-samples/" + sample);
    REQUIRE(stream.ok());
    for (const char* name : test::kBundledFaces) {
      INFO(sample << " on " << name);
      Scene s = scene(name);
      const std::vector<uint8_t> first = shot(s, anim::sample(stream.value(), 0.0));
      size_t most = 0;
      const double length = fap::duration(stream.value());
      for (int k = 1; k <= 8; ++k)
        most = std::max(
            most, changedPixels(first, shot(s, anim::sample(stream.value(), length * k / 8.0))));
      // at 320×240, a mouth opening or a smile changes well over a thousand pixels
      CHECK(most > 1000);
    }
  }
}

namespace {

// The face rendered at width × height, anti-aliased as `aa` says.
std::vector<uint8_t> renderAt(const Scene& s, int width, int height, render::AntiAliasing aa,
                              const fap::Frame& frame = {}) {
  render::RenderOptions o;
  o.width = width;
  o.height = height;
  o.antialiasing = aa;
  auto r = render::Renderer::create(s.face, s.rig, o);
  REQUIRE(r.ok());
  face::Pose pose = face::restPose(s.rig);
  face::deform(s.rig, frame, pose);
  r.value()->draw(pose);
  return r.value()->pixels();
}

// The root mean square difference of two RGB pictures, 0..1.
double rmse(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  REQUIRE(a.size() == b.size());
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = (static_cast<double>(a[i]) - static_cast<double>(b[i])) / 255.0;
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace

TEST_CASE("render: a shot is close to a 4x supersampled render of the same frame (anti-aliased)") {
  // At the size people see (640x480: outlines 2.2 pixels wide).
  for (const char* name : test::kBundledFaces) {
    INFO(name);
    Scene s = scene(name);
    fap::Frame smile;
    fap::setValue(smile, fap::Fap::open_jaw, 300);
    fap::setValue(smile, fap::Fap::raise_l_cornerlip, 200);
    fap::setValue(smile, fap::Fap::raise_r_cornerlip, 200);
    constexpr int w = 640, h = 480, k = 4;
    // The reference: k × k samples per pixel, each a plain render's pixel, averaged.
    const std::vector<uint8_t> big = renderAt(s, w * k, h * k, render::AntiAliasing::none, smile);
    std::vector<uint8_t> reference(static_cast<size_t>(w * h * 3));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < 3; ++c) {
          int sum = 0;
          for (int dy = 0; dy < k; ++dy)
            for (int dx = 0; dx < k; ++dx)
              sum += big[static_cast<size_t>(((y * k + dy) * w * k + x * k + dx) * 3 + c)];
          reference[static_cast<size_t>((y * w + x) * 3 + c)] =
              static_cast<uint8_t>((sum + k * k / 2) / (k * k));
        }
      }
    }
    const double aliased = rmse(renderAt(s, w, h, render::AntiAliasing::none, smile), reference);
    const double post = rmse(renderAt(s, w, h, render::AntiAliasing::post, smile), reference);
    const double msaa = rmse(renderAt(s, w, h, render::AntiAliasing::msaa, smile), reference);
    MESSAGE(name << ": RMSE against the supersampled render: " << aliased << " without AA, " << post
                 << " with the post pass (the default), " << msaa << " with 4x MSAA");
    // The post pass (FXAA's algorithm) takes off about a third of the error, 4x MSAA more than
    // half (640x480: 0.022 without, 0.015 post, 0.009 MSAA).
    CHECK(post < 0.8 * aliased);
    CHECK(post < 0.02);
    CHECK(msaa < 0.6 * aliased);
  }
}

TEST_CASE("render: irises and pupils are round at any size") {
  // A disc drawn by angle: from the pupil's centre its edge is as far in every direction (an
  // octagon's corners are 8 % farther than its sides). The catch-light sits at the upper left,
  // so the directions measured avoid it.
  Scene s = scene("pip");
  constexpr int w = 1280, h = 960;
  render::RenderOptions o;
  o.width = w;
  o.height = h;
  auto r = render::Renderer::create(s.face, s.rig, o);
  REQUIRE(r.ok());
  face::Pose pose = face::restPose(s.rig);
  r.value()->draw(pose);
  const std::vector<uint8_t> px = r.value()->pixels();
  // Where the left pupil (feature point 3.5) is in the picture.
  const auto i = fap::featurePointIndex(*fap::featurePointByName("3.5"));
  REQUIRE(i.has_value());
  const auto& p = s.face.points.position[static_cast<size_t>(*i)];
  const glm::vec2 at = r.value()->project(glm::vec3(p[0], p[1], p[2]));
  auto dark = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= w || y >= h) return false;
    const size_t k = static_cast<size_t>((y * w + x) * 3);
    return px[k] < 16 && px[k + 1] < 16 && px[k + 2] < 20;  // the pupil, not the outline
  };
  // The box of the dark pixels around it: the pupil.
  int x0 = w, x1 = 0, y0 = h, y1 = 0;
  for (int y = static_cast<int>(at.y) - 60; y < static_cast<int>(at.y) + 60; ++y)
    for (int x = static_cast<int>(at.x) - 60; x < static_cast<int>(at.x) + 60; ++x)
      if (dark(x, y)) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  REQUIRE(x1 - x0 > 20);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  auto radius = [&](double dx, double dy) {
    const double len = std::hypot(dx, dy);
    double t = 0;
    while (t < 100 && dark(static_cast<int>(std::lround(cx + t * dx / len)),
                           static_cast<int>(std::lround(cy + t * dy / len))))
      t += 0.25;
    return t;
  };
  const double right = radius(1, 0);
  MESSAGE("pupil box " << x1 - x0 << " x " << y1 - y0 << ", radii: right " << right << ", down "
                       << radius(0, 1) << ", down-right " << radius(1, 1) << ", down-left "
                       << radius(-1, 1) << ", 22.5 deg " << radius(0.924, 0.383));
  REQUIRE(right > 10);
  CHECK(std::abs((x1 - x0) - (y1 - y0)) <= 2);
  for (double d : {radius(0, 1), radius(1, 1), radius(-1, 1), radius(0.924, 0.383)})
    CHECK(std::abs(d - right) / right < 0.05);
}

TEST_CASE("render: a contact sheet lays cells out in rows with a label under each") {
  Scene s = scene("pip");
  const auto& o = s.renderer->options();
  render::Image cell{o.width, o.height, shot(s, fap::Frame{})};
  const uint8_t paper[3] = {255, 255, 255};
  const render::Image sheet =
      render::contactSheet({cell, cell, cell}, {"a", "bb", "ccc"}, 2, paper);
  CHECK(sheet.width == 2 * o.width);
  CHECK(sheet.height > 2 * o.height);
  // The first cell is copied as it is; the empty fourth place is paper.
  CHECK(std::equal(cell.rgb.begin(), cell.rgb.begin() + o.width * 3, sheet.rgb.begin()));
  const size_t last = sheet.rgb.size() - 3;
  CHECK(sheet.rgb[last] == 255);
  // The labels left ink below the first row of cells.
  const int label_row = o.height + 2;
  size_t ink = 0;
  for (int y = label_row; y < label_row + 14; ++y) {
    for (int x = 0; x < sheet.width; ++x) {
      if (sheet.rgb[(static_cast<size_t>(y) * static_cast<size_t>(sheet.width) +
                     static_cast<size_t>(x)) *
                    3] < 100)
        ++ink;
    }
  }
  CHECK(ink > 20);
}

TEST_CASE("render: the eyes carry a white highlight") {
  Scene s = scene("pip");
  const std::vector<uint8_t> px = shot(s, fap::Frame{});
  size_t white = 0;
  for (size_t i = 0; i + 2 < px.size(); i += 3) {
    if (px[i] == 255 && px[i + 1] == 255 && px[i + 2] == 255) ++white;
  }
  CHECK(white > 4);
}

TEST_CASE("render: a material's texture colours its mesh, and an undecodable image is named") {
  context();
  auto f = face::loadFace(std::string(TOON_SOURCE_DIR) + "/faces/models/pip.glb");
  REQUIRE(f.ok());
  face::Face tf = f.value();
  const auto skin = face::findObject(tf, face::ObjectKind::skin);
  REQUIRE(skin);
  face::Object& obj = tf.objects[static_cast<size_t>(*skin)];
  // A 2 × 1 texture, red on the left (u < 0.5), green on the right; the face's left (+x, the
  // picture's right) samples the green texel.
  const std::vector<uint8_t> texels = {255, 0, 0, 0, 255, 0};
  const std::string path = std::filesystem::temp_directory_path() / "toon_texture.png";
  REQUIRE(render::writeImage(path, render::Image{2, 1, texels}).ok());
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  tf.images.push_back({"split", "image/png", bytes});
  face::Material white{"textured", glm::vec4(1.0f), static_cast<int>(tf.images.size()) - 1};
  tf.materials.push_back(white);
  for (face::Submesh& s : obj.submeshes)
    s.material = static_cast<int>(tf.materials.size()) - 1;
  obj.uvs.resize(obj.positions.size());
  for (size_t i = 0; i < obj.positions.size(); ++i)
    obj.uvs[i] = glm::vec2(obj.positions[i].x > 0 ? 0.75f : 0.25f, 0.5f);
  auto rig = face::buildRig(tf);
  REQUIRE(rig.ok());
  render::RenderOptions o;
  o.width = 160;
  o.height = 120;
  auto r = render::Renderer::create(tf, rig.value(), o);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().text()));
  face::Pose pose = face::restPose(rig.value());
  r.value()->draw(pose);
  const std::vector<uint8_t> px = r.value()->pixels();
  size_t red_left = 0, green_right = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      const size_t i = 3 * static_cast<size_t>(y * o.width + x);
      const bool red = px[i] > 120 && px[i + 1] < 40 && px[i + 2] < 40;
      const bool green = px[i + 1] > 120 && px[i] < 40 && px[i + 2] < 40;
      if (x < o.width / 2 && red) ++red_left;
      if (x > o.width / 2 && green) ++green_right;
    }
  CHECK(red_left > 500);
  CHECK(green_right > 500);
  // junk where the image should be
  tf.images.back().bytes = {1, 2, 3, 4};
  auto broken = render::Renderer::create(tf, rig.value(), o);
  REQUIRE_FALSE(broken.ok());
  CHECK(broken.error().message.find("'split'") != std::string::npos);
  std::filesystem::remove(path);
}

namespace {

namespace fs = std::filesystem;

// A folder with a stand-in `ffmpeg` (a shell script) put first on the PATH while it lives.
struct FakeFfmpeg {
  fs::path dir;
  std::string old_path;
  explicit FakeFfmpeg(const std::string& script)
      : dir(fs::temp_directory_path() / ("toonface-ffmpeg-" + std::to_string(getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir / "bin");
    fs::create_directories(dir / "out");
    const fs::path exe = dir / "bin" / "ffmpeg";
    std::ofstream(exe) << "#!/bin/sh\n" << script << "\n";
    fs::permissions(exe, fs::perms::owner_all);
    old_path = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "/usr/bin:/bin";
    ::setenv("PATH", ((dir / "bin").string() + ":" + old_path).c_str(), 1);
  }
  ~FakeFfmpeg() {
    ::setenv("PATH", old_path.c_str(), 1);
    fs::remove_all(dir);
  }
  size_t outFiles() const {
    return static_cast<size_t>(
        std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()));
  }
};

// Writes up to `frames` small frames into a sink for `path`, then finishes; the first error.
base::Result<std::string> encode(const std::string& path, int frames, bool audio = false) {
  render::VideoFormat format{64, 48, 25.0, {}, {}};
  if (audio) {
    format.write_audio = [](const std::string& wav) {
      std::ofstream(wav) << "RIFF not really";
      return base::Status(base::Ok{});
    };
  }
  auto sink = render::FrameSink::open(path, format, render::SinkKind::video);
  if (!sink) return sink.error();
  const std::vector<uint8_t> rgb(64 * 48 * 3, 128);
  for (int k = 0; k < frames; ++k) {
    if (base::Status s = sink.value()->write(rgb); !s) return s.error();
  }
  return sink.value()->finish();
}

}  // namespace

TEST_CASE("video: ffmpeg killed mid-encode is a clear error and the old target stays intact") {
  // reads a little of the frames, then dies as if the OOM killer took it
  FakeFfmpeg ffmpeg("head -c 20000 >/dev/null; echo 'encoding...' >&2; kill -9 $$");
  const std::string target = (ffmpeg.dir / "out" / "take.mp4").string();
  std::ofstream(target) << "the old take";
  auto r = encode(target, 200, true);
  REQUIRE_FALSE(r.ok());
  INFO(r.error().text());
  CHECK(r.error().file == target);
  CHECK(r.error().message.find("ffmpeg was killed by signal 9") != std::string::npos);
  CHECK(r.error().message.find("encoding...") != std::string::npos);
  CHECK(r.error().message.find("is unchanged") != std::string::npos);
  std::ifstream in(target);
  CHECK(std::string(std::istreambuf_iterator<char>(in), {}) == "the old take");
  CHECK(ffmpeg.outFiles() == 1);  // no part, no WAV, no log, no temporary folder left
}

TEST_CASE("video: ffmpeg's last stderr lines name a failure even when the disk is full") {
  FakeFfmpeg ffmpeg(
      "cat >/dev/null; echo 'frame=  10 fps=0.0' >&2; "
      "echo '[out#0/mp4] Error writing trailer: No space left on device' >&2; exit 1");
  const std::string target = (ffmpeg.dir / "out" / "take.mp4").string();
  auto r = encode(target, 10);
  REQUIRE_FALSE(r.ok());
  INFO(r.error().text());
  CHECK(r.error().message.find("exit status 1") != std::string::npos);
  CHECK(r.error().message.find("No space left on device") != std::string::npos);
  CHECK(r.error().message.find('\n') == std::string::npos);
  CHECK(ffmpeg.outFiles() == 0);
}

TEST_CASE("video: a finished encode renames into place and leaves nothing else beside it") {
  // copies its frames (stdin) to the last argument, the part file
  FakeFfmpeg ffmpeg("for a; do last=$a; done; cat > \"$last\"");
  const std::string target = (ffmpeg.dir / "out" / "take.mp4").string();
  std::ofstream(target) << "the old take";
  auto r = encode(target, 3, true);
  REQUIRE(r.ok());
  CHECK(fs::file_size(target) == 3u * 64 * 48 * 3 / 2);  // YUV 4:2:0
  CHECK(ffmpeg.outFiles() == 1);
}

TEST_CASE("video: rendering over a 0600 take keeps it 0600, and over a link writes through it") {
  FakeFfmpeg ffmpeg("for a; do last=$a; done; cat > \"$last\"");
  const fs::path out = ffmpeg.dir / "out";
  fs::create_directories(out / "real");
  std::ofstream(out / "real" / "take.mp4") << "the old take";
  fs::permissions(out / "real" / "take.mp4", fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink("real/take.mp4", out / "take.mp4");
  auto r = encode((out / "take.mp4").string(), 2);
  REQUIRE(r.ok());
  CHECK(fs::is_symlink(fs::symlink_status(out / "take.mp4")));
  CHECK(fs::file_size(out / "real" / "take.mp4") == 2u * 64 * 48 * 3 / 2);
  CHECK(fs::status(out / "real" / "take.mp4").permissions() ==
        (fs::perms::owner_read | fs::perms::owner_write));
  CHECK(std::distance(fs::directory_iterator(out / "real"), fs::directory_iterator()) == 1);
  fs::create_symlink("real/none.mp4", out / "dangling.mp4");
  auto dangling = encode((out / "dangling.mp4").string(), 1);
  REQUIRE_FALSE(dangling.ok());
  CHECK(dangling.error().message.find("symbolic link") != std::string::npos);
}

TEST_CASE("video: frames go to ffmpeg as BT.709 studio-range YUV 4:2:0, odd sides repeated") {
  // 3 × 3: white, black and pure primaries; the last column and row repeat into the 4 × 4 planes
  const std::vector<uint8_t> rgb = {255, 255, 255, 0, 0, 0,   255, 0,   0,  //
                                    0,   255, 0,   0, 0, 255, 0,   0,   0,  //
                                    255, 255, 255, 0, 0, 0,   128, 128, 128};
  std::vector<uint8_t> yuv;
  render::rgbToYuv420(rgb, 3, 3, yuv);
  REQUIRE(yuv.size() == 16u + 4u + 4u);
  auto y = [&](int x, int row) { return static_cast<int>(yuv[static_cast<size_t>(row * 4 + x)]); };
  CHECK(y(0, 0) == 235);  // white
  CHECK(y(1, 0) == 16);   // black
  // BT.709: Y = 16 + 219 (0.2126 R + 0.7152 G + 0.0722 B), within a step of rounding
  CHECK(std::abs(y(2, 0) - 63) <= 1);   // red
  CHECK(std::abs(y(0, 1) - 173) <= 1);  // green
  CHECK(std::abs(y(1, 1) - 32) <= 1);   // blue
  CHECK(y(3, 0) == y(2, 0));            // the repeated column
  for (int x = 0; x < 4; ++x)
    CHECK(y(x, 3) == y(x, 2));  // the repeated row
  // the bottom-right chroma block is grey and a repeated grey: no colour
  CHECK(std::abs(static_cast<int>(yuv[16 + 3]) - 128) <= 1);
  CHECK(std::abs(static_cast<int>(yuv[20 + 3]) - 128) <= 1);
  // the top-left block (white, black, green, blue): Cb = 128 + 224 (B − Y') / 1.8556 averaged
  const double r = 0.25 * (1 + 0 + 0 + 0), g = 0.25 * (1 + 0 + 1 + 0), b = 0.25 * (1 + 0 + 0 + 1);
  const double luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  CHECK(std::abs(yuv[16] - (128 + 224 * (b - luma) / 1.8556)) <= 1.5);
  CHECK(std::abs(yuv[20] - (128 + 224 * (r - luma) / 1.5748)) <= 1.5);
  render::rgbToYuv420(rgb, 4, 3, yuv);  // not a 4 × 3 picture: refused, nothing read past it
  CHECK(yuv.empty());
}

TEST_CASE("video: colours come back out of ffmpeg as they went in (the stream says BT.709)") {
  if (!render::ffmpegAvailable()) return;  // installed by tools/test; PNG frames serve without
  const fs::path dir = fs::temp_directory_path() / ("toonface-colour-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "c.mp4").string();
  // four flat quarters: skin, sky, a dark outline brown, a saturated red
  const int w = 64, h = 48;
  const uint8_t quarter[4][3] = {{232, 182, 150}, {237, 242, 250}, {31, 20, 18}, {220, 40, 40}};
  std::vector<uint8_t> rgb(static_cast<size_t>(w * h * 3));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      std::copy_n(quarter[(y >= h / 2) * 2 + (x >= w / 2)], 3, rgb.begin() + 3 * (y * w + x));
  {
    auto sink = render::FrameSink::open(path, render::VideoFormat{w, h, 25.0, {}, {}},
                                        render::SinkKind::video);
    REQUIRE(sink.ok());
    for (int k = 0; k < 3; ++k)
      REQUIRE(sink.value()->write(rgb).ok());
    REQUIRE(sink.value()->finish().ok());
  }
  const std::string raw = (dir / "c.rgb").string();
  const std::string cmd =
      "ffmpeg -v error -y -i '" + path + "' -frames:v 1 -f rawvideo -pix_fmt rgb24 '" + raw + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(raw, std::ios::binary);
  const std::vector<uint8_t> back((std::istreambuf_iterator<char>(in)), {});
  REQUIRE(back.size() == rgb.size());
  // each quarter's centre, where no block or chroma edge reaches
  for (int q = 0; q < 4; ++q) {
    const int x = (q % 2) * w / 2 + w / 4, y = (q / 2) * h / 2 + h / 4;
    for (int c = 0; c < 3; ++c) {
      INFO("quarter " << q << " channel " << c);
      CHECK(std::abs(back[static_cast<size_t>(3 * (y * w + x) + c)] - quarter[q][c]) <= 3);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("render: readRaw then finishPicture is readPixels, for each anti-aliasing") {
  Scene s = scene("pip");
  for (const render::AntiAliasing aa :
       {render::AntiAliasing::post, render::AntiAliasing::none, render::AntiAliasing::msaa}) {
    render::RenderOptions o;
    o.width = 161;  // odd, so that turning the rows upright meets a middle row
    o.height = 121;
    o.antialiasing = aa;
    auto renderer = render::Renderer::create(s.face, s.rig, o);
    REQUIRE(renderer.ok());
    renderer.value()->draw(face::restPose(s.rig));
    const std::vector<uint8_t> finished = renderer.value()->pixels();
    std::vector<uint8_t> raw, scratch;
    renderer.value()->readRaw(raw);
    CHECK(raw != finished);  // bottom row first
    render::finishPicture(raw, o.width, o.height, renderer.value()->antialiasing(), scratch);
    CHECK(raw == finished);
  }
}

TEST_CASE("video: the format's prepare runs on every frame before the sink writes it") {
  FakeFfmpeg ffmpeg("for a; do last=$a; done; cat > \"$last\"");
  const std::string target = (ffmpeg.dir / "out" / "take.mp4").string();
  render::VideoFormat format{4, 2, 25.0, {}, {}};
  format.prepare = [](std::vector<uint8_t>& frame) { std::fill(frame.begin(), frame.end(), 200); };
  auto sink = render::FrameSink::open(target, format, render::SinkKind::video);
  REQUIRE(sink.ok());
  for (int k = 0; k < 3; ++k)
    REQUIRE(sink.value()->write(std::vector<uint8_t>(4 * 2 * 3, 10)).ok());
  REQUIRE(sink.value()->finish().ok());
  std::ifstream in(target, std::ios::binary);
  const std::vector<uint8_t> piped((std::istreambuf_iterator<char>(in)), {});
  REQUIRE(piped.size() == 3u * (8 + 2 + 2));
  // grey 200 is Y 188 and no colour, in every frame the prepare saw
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 8; ++i)
      CHECK(piped[static_cast<size_t>(12 * k + i)] == 188);
    for (int i = 8; i < 12; ++i)
      CHECK(piped[static_cast<size_t>(12 * k + i)] == 128);
  }
}

TEST_CASE("writeImage: the name picks PNG or JPEG, and a format given wins over the name") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("toonface-image-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const render::Image image{2, 2, std::vector<uint8_t>(12, 200)};
  auto head = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::string bytes(4, '\0');
    in.read(bytes.data(), 4);
    return bytes;
  };
  REQUIRE(render::writeImage((dir / "a.png").string(), image).ok());
  REQUIRE(render::writeImage((dir / "a.JPG").string(), image).ok());
  REQUIRE(render::writeImage((dir / "b.jpg").string(), image, render::ImageFormat::png).ok());
  CHECK(head(dir / "a.png") == "\x89PNG");
  CHECK(head(dir / "a.JPG").substr(0, 2) == "\xFF\xD8");
  CHECK(head(dir / "b.jpg") == "\x89PNG");
  auto bad = render::writeImage((dir / "a.gif").string(), image);
  REQUIRE(!bad.ok());
  CHECK(bad.error().message.find("unknown picture format") != std::string::npos);
  CHECK(!fs::exists(dir / "a.gif"));
  fs::remove_all(dir);
}
