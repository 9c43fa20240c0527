// Expressions that read at the size people see them: the committed emotion sets change a clear
// share of each bundled face at 640x480 (the brows and eyes too, where FACS says they move), and
// the viseme shapes stay apart at thumbnail size.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "../bundled_faces.h"
#include "toon/anim/layers.h"
#include "toon/face/gltf_io.h"
#include "toon/fap/expression_sets.h"
#include "toon/render/offscreen.h"
#include "toon/render/renderer.h"

using namespace toon;

namespace {

render::OffscreenContext& context() {
  static std::unique_ptr<render::OffscreenContext> c = [] {
    auto r = render::OffscreenContext::create();
    REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().text()));
    return std::move(r.value());
  }();
  return *c;
}

struct Look {
  face::Face face;
  face::Rig rig;
  fap::ExpressionSets sets;
  std::unique_ptr<render::Renderer> renderer;

  Look(const char* name, int width, int height) {
    context();
    auto f = face::loadFace(std::string(TOON_SOURCE_DIR) + "/faces/models/" + name + ".glb");
    REQUIRE(f.ok());
    face = std::move(f.value());
    auto r = face::buildRig(face);
    REQUIRE(r.ok());
    rig = std::move(r.value());
    auto s = fap::readExpressionSets(std::string(TOON_SOURCE_DIR) + "/expressions/sets/" + name);
    REQUIRE(s.ok());
    sets = s.value();
    render::RenderOptions o;
    o.width = width;
    o.height = height;
    // The shares below were measured (before and after the FACS sets) with 4x MSAA; the default
    // FXAA-like filter smears edges and lowers every share a little, which is not the shapes'
    // doing.
    o.antialiasing = render::AntiAliasing::msaa;
    auto rr = render::Renderer::create(face, rig, o);
    REQUIRE_MESSAGE(rr.ok(), (rr.ok() ? "" : rr.error().text()));
    renderer = std::move(rr.value());
  }

  std::vector<uint8_t> shot(const fap::Frame& frame) {
    face::Pose pose = face::restPose(rig);
    face::deform(rig, frame, pose);
    renderer->draw(pose);
    return renderer->pixels();
  }
};

// A pixel changed visibly: some channel by more than 8 of 255 (not the last bit of shading).
bool changed(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t i) {
  for (size_t k = 0; k < 3; ++k)
    if (std::abs(a[3 * i + k] - b[3 * i + k]) > 8) return true;
  return false;
}

// The face's pixels: those that are not the background's colour (the top-left corner's).
size_t facePixels(const std::vector<uint8_t>& px) {
  size_t n = 0;
  for (size_t i = 0; i < px.size() / 3; ++i)
    for (size_t k = 0; k < 3; ++k)
      if (std::abs(px[3 * i + k] - px[k]) > 2) {
        ++n;
        break;
      }
  return n;
}

// A pixel rectangle [x0, x1) × [y0, y1).
struct Box {
  int x0, y0, x1, y1;
};

// Round the brows and eyes in the picture: the projected brow, lid and eye-corner points, with a
// margin of a third of the eye separation (half of it above, where brows go).
Box upperFace(const Look& l) {
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  const fap::FeaturePointId points[] = {{4, 1}, {4, 2}, {4, 3}, {4, 4}, {4, 5}, {4, 6},  {3, 1},
                                        {3, 2}, {3, 3}, {3, 4}, {3, 7}, {3, 8}, {3, 11}, {3, 12}};
  for (fap::FeaturePointId id : points) {
    const glm::vec2 p = l.renderer->project(l.rig.points[face::rigPointIndex(id)]);
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const glm::vec2 a = l.renderer->project(l.rig.points[face::rigPointIndex({3, 5})]);
  const glm::vec2 b = l.renderer->project(l.rig.points[face::rigPointIndex({3, 6})]);
  const float es = glm::length(a - b);
  return {static_cast<int>(x0 - es / 3), static_cast<int>(y0 - es / 2),
          static_cast<int>(x1 + es / 3), static_cast<int>(y1 + es / 3)};
}

size_t changedIn(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int width,
                 const Box& box) {
  size_t n = 0;
  const int height = static_cast<int>(a.size() / 3) / width;
  for (int y = std::max(0, box.y0); y < std::min(height, box.y1); ++y)
    for (int x = std::max(0, box.x0); x < std::min(width, box.x1); ++x)
      n += changed(a, b, static_cast<size_t>(y * width + x)) ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE(
    "render: every emotion changes a clear share of the face at 640x480, brows and eyes too") {
  for (const char* name : test::kBundledFaces) {
    INFO(name);
    Look l(name, 640, 480);
    const std::vector<uint8_t> neutral = l.shot({});
    const double face = static_cast<double>(facePixels(neutral));
    REQUIRE(face > 640 * 480 / 10);
    const Box upper = upperFace(l);
    std::string shares;
    for (const fap::ExpressionInfo& e : fap::expressionTable()) {
      const auto i = static_cast<size_t>(e.expression);
      if (i == 0) continue;
      const std::vector<uint8_t> px = l.shot(l.sets.emotions[i]);
      size_t n = 0;
      for (size_t p = 0; p < px.size() / 3; ++p)
        n += changed(neutral, px, p) ? 1 : 0;
      const double share = static_cast<double>(n) / face;
      const double upper_share = static_cast<double>(changedIn(neutral, px, 640, upper)) / face;
      shares += " " + std::string(e.name) + " " + std::to_string(std::lround(1000 * share) / 10.0) +
                "% (brows/eyes " + std::to_string(std::lround(1000 * upper_share) / 10.0) + "%)";
      INFO(name << " " << e.name << ": " << 100 * share << " % of the face changed, "
                << 100 * upper_share << " % round the brows and eyes");
      // the issue asked for 2 %; counted this way (a channel by more than 8/255, over the face's
      // pixels) the sets before FACS changed 3.2-12.4 %; with FACS every emotion of pip, olli and
      // bo changes 3.5 % or more (olli's disgust the least, on its fuller jaw)
      CHECK(share >= 0.03);
      // FACS moves the brows and lids in these four; each shows there at a glance
      if (e.expression == fap::Expression::anger || e.expression == fap::Expression::sadness ||
          e.expression == fap::Expression::fear || e.expression == fap::Expression::surprise)
        CHECK(upper_share >= 0.02);  // before FACS: sadness 1.4 %; now 2.3 % (bo) and more
    }
    MESSAGE(std::string(name) << " at 640x480, changed pixels / face pixels:" << shares);
  }
}

TEST_CASE("render: viseme shapes stay apart at thumbnail size (160x120), at any articulation") {
  for (const char* name : test::kBundledFaces) {
    Look l(name, 160, 120);
    const double face = static_cast<double>(facePixels(l.shot({})));
    double cartoon_least = 1.0;
    for (float articulation : {1.0f, 0.6f}) {
      const anim::VisemeSets sets = anim::articulated(l.sets.visemes, articulation);
      std::vector<std::vector<uint8_t>> px;
      for (const fap::Frame& f : sets)
        px.push_back(l.shot(f));
      // The paper's 13 poses serve 15 visemes: DD and nn share one (docs/pde.md), so nn is left
      // out.
      const auto nn = static_cast<size_t>(fap::Viseme::nn);
      double least = 1.0;
      std::string pair;
      for (size_t a = 1; a < px.size(); ++a)
        for (size_t b = a + 1; b < px.size(); ++b) {
          if (a == nn || b == nn) continue;
          size_t n = 0;
          for (size_t p = 0; p < px[a].size() / 3; ++p)
            n += changed(px[a], px[b], p) ? 1 : 0;
          const double d = static_cast<double>(n) / face;
          if (d < least) {
            least = d;
            pair = std::string(fap::visemeTable()[a].name) + "/" +
                   std::string(fap::visemeTable()[b].name);
          }
        }
      MESSAGE(std::string(name) << " visemes at articulation " << articulation
                                << ": the closest pair " << pair << " differs in " << 100 * least
                                << " % of the face's pixels");
      if (articulation == 1.0f) cartoon_least = least;
      CHECK(least > 0.0);
    }
    INFO(name);
    // before the cartoon visemes: 1.4 % (CH/RR); with them 1.7 % (pip) and 2.0 % (bo), but olli's
    // PP/FF only 1.3 % on its new, fuller jaw; since the jaw turns (issue 16) 2.0 % (pip CH/RR),
    // 2.1 % (olli TH/DD), 2.3 % (bo TH/DD)
    CHECK(cartoon_least >= 0.012);
    // the speech shapes a reader tells apart first
    const auto jaw = [&](fap::Viseme v) {
      return fap::value(l.sets.visemes[static_cast<size_t>(v)], fap::Fap::open_jaw);
    };
    const fap::Frame& ou = l.sets.visemes[static_cast<size_t>(fap::Viseme::ou)];
    const fap::Frame& ff = l.sets.visemes[static_cast<size_t>(fap::Viseme::FF)];
    const fap::Frame& pp = l.sets.visemes[static_cast<size_t>(fap::Viseme::PP)];
    CHECK(jaw(fap::Viseme::aa) > 1.5 * jaw(fap::Viseme::E));      // aa: clearly open
    CHECK(fap::value(ou, fap::Fap::push_t_lip) > 150);            // ou: forward
    CHECK(fap::value(ou, fap::Fap::stretch_l_cornerlip) < -150);  // and round
    CHECK(fap::value(ff, fap::Fap::raise_b_midlip) > 100);        // FF: the lower lip up
    CHECK(fap::value(ff, fap::Fap::push_b_lip) < -50);            // and back, under the teeth
    CHECK(jaw(fap::Viseme::PP) < 30);                             // PP: shut
    CHECK(fap::value(pp, fap::Fap::lower_t_midlip) > 30);         // the lips pressed together
    CHECK(fap::value(pp, fap::Fap::raise_b_midlip) > 30);
  }
}
