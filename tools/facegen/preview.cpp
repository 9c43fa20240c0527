// facegen --preview: a tiny z-buffer rasteriser, so whoever changes the generator can look at the
// faces before the GL renderer exists. Not the product's renderer.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "preview.h"

#include <algorithm>
#include <cmath>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBIW_WINDOWS_UTF8
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wcast-align"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace facegen {

bool writePreview(const toon::face::Face& face,
                  const std::vector<std::vector<glm::vec3>>& positions, const std::string& path,
                  int size, float yaw) {
  const int w = size, h = size;
  std::vector<float> depth(static_cast<size_t>(w * h), -1e30f);
  std::vector<unsigned char> rgb(static_cast<size_t>(w * h * 3), 0);
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = 70, rgb[i + 1] = 90, rgb[i + 2] = 120;
  }
  const float c = std::cos(yaw), s = std::sin(yaw);
  auto view = [&](glm::vec3 p) { return glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z); };
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& obj : positions) {
    for (const glm::vec3& p : obj) {
      lo = glm::min(lo, view(p));
      hi = glm::max(hi, view(p));
    }
  }
  const float scale = 0.9f * static_cast<float>(size) / std::max(hi.x - lo.x, hi.y - lo.y);
  const glm::vec3 mid = 0.5f * (lo + hi);
  const glm::vec3 light = glm::normalize(glm::vec3(-0.4f, 0.6f, 1.0f));
  for (size_t oi = 0; oi < face.objects.size(); ++oi) {
    const auto& obj = face.objects[oi];
    const auto& pos = positions[oi];
    for (const auto& sub : obj.submeshes) {
      glm::vec3 color(0.8f);
      if (sub.material >= 0)
        color = glm::vec3(face.materials[static_cast<size_t>(sub.material)].base_color);
      for (uint32_t t = sub.first_index; t + 2 < sub.first_index + sub.index_count; t += 3) {
        glm::vec3 v[3];
        for (int k = 0; k < 3; ++k) {
          const glm::vec3 q = view(pos[obj.indices[t + static_cast<uint32_t>(k)]]);
          v[k] = glm::vec3((q.x - mid.x) * scale + 0.5f * static_cast<float>(w),
                           (mid.y - q.y) * scale + 0.5f * static_cast<float>(h), q.z);
        }
        const glm::vec3 n3 = glm::cross(view(pos[obj.indices[t + 1]]) - view(pos[obj.indices[t]]),
                                        view(pos[obj.indices[t + 2]]) - view(pos[obj.indices[t]]));
        const float len = glm::length(n3);
        if (len <= 0 || n3.z <= 0) continue;  // back faces are culled, as the renderer does
        const float shade = 0.35f + 0.65f * std::fabs(glm::dot(n3 / len, light));
        const int x0 =
            std::max(0, static_cast<int>(std::floor(std::min({v[0].x, v[1].x, v[2].x}))));
        const int x1 =
            std::min(w - 1, static_cast<int>(std::ceil(std::max({v[0].x, v[1].x, v[2].x}))));
        const int y0 =
            std::max(0, static_cast<int>(std::floor(std::min({v[0].y, v[1].y, v[2].y}))));
        const int y1 =
            std::min(h - 1, static_cast<int>(std::ceil(std::max({v[0].y, v[1].y, v[2].y}))));
        const float area =
            (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
        if (std::fabs(area) < 1e-12f) continue;
        for (int y = y0; y <= y1; ++y) {
          for (int x = x0; x <= x1; ++x) {
            const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;
            const float w0 = ((v[1].x - px) * (v[2].y - py) - (v[1].y - py) * (v[2].x - px)) / area;
            const float w1 = ((v[2].x - px) * (v[0].y - py) - (v[2].y - py) * (v[0].x - px)) / area;
            const float w2 = 1 - w0 - w1;
            if (w0 < 0 || w1 < 0 || w2 < 0) continue;
            const float z = w0 * v[0].z + w1 * v[1].z + w2 * v[2].z;
            const size_t at = static_cast<size_t>(y * w + x);
            if (z <= depth[at]) continue;
            depth[at] = z;
            for (int k = 0; k < 3; ++k) {
              rgb[at * 3 + static_cast<size_t>(k)] =
                  static_cast<unsigned char>(std::clamp(color[k] * shade * 255.0f, 0.0f, 255.0f));
            }
          }
        }
      }
    }
  }
  return stbi_write_png(path.c_str(), w, h, 3, rgb.data(), w * 3) != 0;
}

}  // namespace facegen
