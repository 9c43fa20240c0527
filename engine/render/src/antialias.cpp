// SPDX-License-Identifier: GPL-3.0-or-later
#include "antialias.h"

#include <algorithm>
#include <cmath>

namespace toon::render {

void antialias(std::vector<uint8_t>& rgb, int width, int height, std::vector<uint8_t>& scratch) {
  if (width < 3 || height < 3) return;
  const auto w = static_cast<size_t>(width);
  const auto h = static_cast<size_t>(height);
  // scratch: the luma of every pixel, an untouched copy of the picture read from, and a row's cross
  // ranges where they pass the quick test (0 elsewhere).
  scratch.resize(w * h + w * h * 3 + w);
  uint8_t* luma = scratch.data();
  uint8_t* src = scratch.data() + w * h;
  uint8_t* edge = src + w * h * 3;
  std::copy(rgb.begin(), rgb.end(), src);
  for (size_t i = 0; i < w * h; ++i) {
    const uint8_t* p = src + 3 * i;
    luma[i] = static_cast<uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2] + 128) >> 8);
  }
  auto L = [&](size_t x, size_t y) { return static_cast<float>(luma[y * w + x]) / 255.0f; };
  constexpr float kSubpix = 0.75f;
  constexpr int kSteps = 12;
  // The quick test, on integers: a pixel is looked at where its cross's luma range is at least
  // FXAA's minimum threshold (0.0312 of full scale: 8 of 255) and an eighth of the cross's
  // brightest. A row's ranges are found first in a loop the compiler vectorises; most of a cartoon
  // is flat and never gets further.
  for (size_t y = 1; y + 1 < h; ++y) {
    const uint8_t* row = luma + y * w;
    for (size_t x = 1; x + 1 < w; ++x) {
      const uint8_t m = row[x], n = row[x - w], s = row[x + w], e = row[x + 1], wv = row[x - 1];
      const uint8_t hi = std::max(std::max(std::max(m, n), std::max(s, e)), wv);
      const uint8_t lo = std::min(std::min(std::min(m, n), std::min(s, e)), wv);
      const int range = hi - lo;
      edge[x] = static_cast<uint8_t>(range >= 8 && 8 * range >= hi ? range : 0);
    }
    for (size_t x = 1; x + 1 < w; ++x) {
      if (edge[x] == 0) continue;
      const int range_i = edge[x];
      const float lm = L(x, y), ln = L(x, y - 1), ls = L(x, y + 1), le = L(x + 1, y),
                  lw = L(x - 1, y);
      const float lnw = L(x - 1, y - 1), lne = L(x + 1, y - 1), lsw = L(x - 1, y + 1),
                  lse = L(x + 1, y + 1);
      const float range = static_cast<float>(range_i) / 255.0f;
      const float edge_vert = std::abs(0.25f * lnw - 0.5f * lw + 0.25f * lsw) +
                              std::abs(0.5f * ln - lm + 0.5f * ls) +
                              std::abs(0.25f * lne - 0.5f * le + 0.25f * lse);
      const float edge_horz = std::abs(0.25f * lnw - 0.5f * ln + 0.25f * lne) +
                              std::abs(0.5f * lw - lm + 0.5f * le) +
                              std::abs(0.25f * lsw - 0.5f * ls + 0.25f * lse);
      const bool horizontal = edge_horz >= edge_vert;  // the edge runs along x
      // How much the pixel stands out of its neighbourhood.
      const float average = ((ln + ls + le + lw) * 2.0f + (lnw + lne + lsw + lse)) / 12.0f;
      const float sub_a = std::clamp(std::abs(average - lm) / range, 0.0f, 1.0f);
      const float sub_b = (-2.0f * sub_a + 3.0f) * sub_a * sub_a;
      const float subpix = sub_b * sub_b * kSubpix;
      // Which side of the edge: the steeper.
      const float l1 = horizontal ? ln : lw, l2 = horizontal ? ls : le;
      const float g1 = std::abs(l1 - lm), g2 = std::abs(l2 - lm);
      const bool first = g1 >= g2;
      const float side_luma = first ? l1 : l2;
      const float gradient = 0.25f * std::max(g1, g2);
      const float local = 0.5f * (side_luma + lm);
      // Walk along the edge, on the line between this row (column) and the side's, to both ends.
      const long dx = horizontal ? 1 : 0, dy = horizontal ? 0 : 1;
      const long ox = horizontal ? 0 : (first ? -1 : 1), oy = horizontal ? (first ? -1 : 1) : 0;
      auto along = [&](long k, float& end) {
        for (long i = 1; i <= kSteps; ++i) {
          const long px = static_cast<long>(x) + k * i * dx, py = static_cast<long>(y) + k * i * dy;
          if (px < 0 || py < 0 || px + ox < 0 || py + oy < 0 || px >= width || py >= height ||
              px + ox >= width || py + oy >= height) {
            end = local;
            return static_cast<float>(i);
          }
          end = 0.5f * (L(static_cast<size_t>(px), static_cast<size_t>(py)) +
                        L(static_cast<size_t>(px + ox), static_cast<size_t>(py + oy)));
          if (std::abs(end - local) >= gradient) return static_cast<float>(i);
        }
        return static_cast<float>(kSteps);
      };
      float end_n = local, end_p = local;
      const float dist_n = along(-1, end_n), dist_p = along(1, end_p);
      const bool centre_smaller = lm - local < 0.0f;
      const bool nearer_n = dist_n < dist_p;
      const float end_delta = (nearer_n ? end_n : end_p) - local;
      // Blended only where the nearer end's luma goes the other way from the centre's.
      const float edge_offset = (end_delta < 0.0f) != centre_smaller
                                    ? 0.5f - std::min(dist_n, dist_p) / (dist_n + dist_p)
                                    : 0.0f;
      const float t = std::max(edge_offset, subpix);
      if (t <= 0.0f) continue;
      const size_t other = (y + static_cast<size_t>(oy)) * w + (x + static_cast<size_t>(ox));
      const uint8_t* a = src + 3 * (y * w + x);
      const uint8_t* b = src + 3 * other;
      uint8_t* out = rgb.data() + 3 * (y * w + x);
      for (int c = 0; c < 3; ++c)
        out[c] = static_cast<uint8_t>(std::lround(a[c] + t * (static_cast<float>(b[c]) - a[c])));
    }
  }
}

}  // namespace toon::render
