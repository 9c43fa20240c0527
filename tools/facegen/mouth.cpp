// facegen: the mouth — lips along the mouth line, teeth, tongue and the mouth's inside.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "maker.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace toon::facegen {

void Maker::addLips() {
  auto mouth_line = [&](float s) {  // s in [-1, 1], +1 the face's left corner
    const float x = s * 0.5f * q.mouth_width;
    const float y = q.mouth_height + q.smile * s * s;
    float th = 0, ph = 0;
    skinFront(q, x, y, &th, &ph);
    return std::make_pair(skinAt(q, th, ph) + skinNormal(q, th, ph) * 0.002f,
                          skinNormal(q, th, ph));
  };
  for (int upper = 1; upper >= 0; --upper) {
    const float sgn = upper ? 1.0f : -1.0f;
    Builder b;
    const int nu = 4 * res(4);  // along the mouth: a multiple of 4, so s = 0, ±0.5 are rows
    b.grid(
        res(8), nu,
        [&](float v, float u) {  // grid u: around (closed), grid v: along
          const float s = 2 * u - 1;
          auto [pt, n] = mouth_line(s);
          const float h =
              q.lip_thickness * (upper ? 0.8f : 1.0f) * std::pow(std::max(0.0f, 1 - s * s), 0.6f);
          const float a =
              v * 2 * kPi;  // around the tube; a = 0 at the mouth line's side facing out
          const vec3 up(0, sgn, 0);
          // centre above (upper) or below the line by h/2; the tube touches the line at its inner
          // edge
          return pt + up * (0.5f * h * (1 - std::cos(a))) + n * (0.45f * h * std::sin(a)) * sgn;
        },
        m_lip, true);
    const std::string name = upper ? "lip.upper" : "lip.lower";
    addObject(f, b.object(name));
    const Object& lip = f.objects.back();
    auto contour = [&](float s, bool inner) {
      auto [pt, n] = mouth_line(s);
      const float h =
          q.lip_thickness * (upper ? 0.8f : 1.0f) * std::pow(std::max(0.0f, 1 - s * s), 0.6f);
      return snap(lip, inner ? pt : pt + vec3(0, sgn * h, 0));
    };
    if (upper) {
      fp["2.2"] = contour(0, true);
      fp["2.6"] = contour(0.5f, true);
      fp["2.7"] = contour(-0.5f, true);
      fp["2.4"] = contour(1, true);
      fp["2.5"] = contour(-1, true);
      fp["8.1"] = contour(0, false);
      fp["8.5"] = contour(0.5f, false);
      fp["8.6"] = contour(-0.5f, false);
      fp["8.10"] = contour(0.25f, false);
      fp["8.9"] = contour(-0.25f, false);
      for (const char* id : {"2.2", "2.6", "2.7", "2.4", "2.5", "8.1", "8.5", "8.6", "8.9", "8.10"})
        owner[id] = name;
      // Outer corners: just beyond the inner ones, on the skin.
      fp["8.3"] = mouth_line(1.08f).first;
      fp["8.4"] = mouth_line(-1.08f).first;
      owner["8.3"] = owner["8.4"] = "skin";
    } else {
      fp["2.3"] = contour(0, true);
      fp["2.8"] = contour(0.5f, true);
      fp["2.9"] = contour(-0.5f, true);
      fp["8.2"] = contour(0, false);
      fp["8.7"] = contour(0.5f, false);
      fp["8.8"] = contour(-0.5f, false);
      for (const char* id : {"2.3", "2.8", "2.9", "8.2", "8.7", "8.8"})
        owner[id] = name;
    }
  }
  // Cupid's bow a touch higher than the outer lip's middle.
  fp["8.9"].y += 0.0008f;
  fp["8.10"].y += 0.0008f;
}

void Maker::addTeeth() {
  const float mz = mouth_centre.z;
  const float mw = 0.5f * q.mouth_width;
  for (int upper = 1; upper >= 0; --upper) {
    const float sgn = upper ? 1.0f : -1.0f;
    const float top = q.mouth_height + sgn * 0.2f * q.lip_thickness;
    const float h = 0.75f * q.lip_thickness;
    Builder b;
    b.grid(
        res(6), res(14),
        [&](float v, float u) {         // grid u: around (closed), grid v: along
          const float s = 2 * u - 1;    // along the arch
          const float a = v * 2 * kPi;  // around a rounded cross-section
          const float x = s * mw * 0.85f;
          const float z = mz - 0.012f - 0.5f * mw * s * s;
          return vec3(x, top + sgn * 0.5f * h * (1 - std::cos(a)), z + 0.0025f * std::sin(a));
        },
        m_teeth, true);
    const std::string name = upper ? "teeth.upper" : "teeth.lower";
    addObject(f, b.object(name));
    const vec3 front(0, 0, mz - 0.012f + 0.0025f);
    fp[upper ? "9.8" : "9.11"] = front + vec3(0, top + sgn * h, 0) - vec3(0, 0, 0.002f);
    fp[upper ? "9.10" : "9.9"] = front + vec3(0, top, 0);
    // 9.8 top of upper teeth, 9.10 bottom of upper; 9.11 top of lower, 9.9 bottom of lower
    if (!upper) std::swap(fp["9.11"], fp["9.9"]);
    owner[upper ? "9.8" : "9.11"] = owner[upper ? "9.10" : "9.9"] = name;
  }
}

void Maker::addTongue() {
  const float mz = mouth_centre.z;
  const float mw = 0.5f * q.mouth_width;
  {
    const vec3 c(0, q.mouth_height - 0.9f * q.lip_thickness, mz - 0.03f);
    const vec3 rad(0.75f * mw, 0.35f * q.lip_thickness, 0.028f);
    Builder b;
    b.grid(
        res(12), res(8),
        [&](float u, float v) {
          const float a = (0.5f - v) * kPi, w = u * 2 * kPi;
          const float flat = a > 0 ? 0.6f : 1.0f;
          return c + vec3(rad.x * std::cos(a) * std::sin(w), flat * rad.y * std::sin(a),
                          rad.z * std::cos(a) * std::cos(w));
        },
        m_tongue, true);
    addObject(f, b.object("tongue"));
    const Object& t = f.objects.back();
    fp["6.1"] = snap(t, c + vec3(0, 0, rad.z));
    fp["6.2"] = snap(t, c + vec3(0, 0.6f * rad.y, 0));
    fp["6.3"] = snap(t, c + vec3(rad.x, 0, 0));
    fp["6.4"] = snap(t, c + vec3(-rad.x, 0, 0));
    for (const char* id : {"6.1", "6.2", "6.3", "6.4"})
      owner[id] = "tongue";
  }
}

void Maker::addMouthCavity() {
  const float mz = mouth_centre.z;
  const float mw = 0.5f * q.mouth_width;
  {
    // A closed ellipsoid facing inward around teeth and tongue. Drawn with back faces culled, only
    // its far inside shows, and only through the mouth: what pokes out of the skin faces away.
    const vec3 c(0, q.mouth_height - 0.8f * q.lip_thickness, mz - 0.032f);
    const vec3 rad(1.15f * mw, 2.4f * q.lip_thickness + 0.01f, 0.042f);
    Builder b;
    b.grid(
        res(14), res(10),
        [&](float u, float v) {
          const float a = (0.5f - v) * kPi, w = u * 2 * kPi;
          vec3 pt = c + vec3(rad.x * std::cos(a) * std::sin(w), rad.y * std::sin(a),
                             rad.z * std::cos(a) * std::cos(w));
          // Its front stays a little inside the skin: where it came out (below the mouth,
          // where the chin recedes), its inside showed as a dark crease on a turned face.
          if (pt.z > c.z) pt.z = std::min(pt.z, skinFront(q, pt.x, pt.y).z - 0.003f);
          return pt;
        },
        m_cavity, true);
    addObject(f, b.object("mouth.cavity", true));
  }
}

}  // namespace toon::facegen
