// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/render/image.h"

#include <algorithm>
#include <cstring>

#include <stb/stb_easy_font.h>

namespace toon::render {

void drawText(Image& image, int x, int y, std::string_view text, int scale,
              const uint8_t color[3]) {
  // stb_easy_font gives quads (4 vertices of x, y, z, colour: 16 bytes each), about 270 bytes a
  // character.
  std::string s(text);
  std::vector<char> buffer(s.size() * 300 + 64);
  const int quads =
      stb_easy_font_print(0, 0, s.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    float v[4][4];
    std::memcpy(v, buffer.data() + static_cast<size_t>(q) * sizeof v, sizeof v);
    const int x0 = std::max(0, x + static_cast<int>(v[0][0]) * scale);
    const int y0 = std::max(0, y + static_cast<int>(v[0][1]) * scale);
    const int x1 = std::min(image.width, x + static_cast<int>(v[2][0]) * scale);
    const int y1 = std::min(image.height, y + static_cast<int>(v[2][1]) * scale);
    for (int py = y0; py < y1; ++py) {
      for (int px = x0; px < x1; ++px) {
        std::memcpy(&image.rgb[(static_cast<size_t>(py) * static_cast<size_t>(image.width) +
                                static_cast<size_t>(px)) *
                               3],
                    color, 3);
      }
    }
  }
}

int textWidth(std::string_view text, int scale) {
  std::string s(text);
  return stb_easy_font_width(s.data()) * scale;
}

Image contactSheet(const std::vector<Image>& cells, const std::vector<std::string>& labels,
                   int columns, const uint8_t background[3]) {
  Image sheet;
  if (cells.empty()) return sheet;
  const int cw = cells[0].width, ch = cells[0].height;
  const int scale = std::max(1, cw / 100);
  const int label_h = 12 * scale + 8;
  const int rows = (static_cast<int>(cells.size()) + columns - 1) / columns;
  sheet.width = columns * cw;
  sheet.height = rows * (ch + label_h);
  sheet.rgb.resize(static_cast<size_t>(sheet.width) * static_cast<size_t>(sheet.height) * 3);
  for (size_t i = 0; i < sheet.rgb.size(); i += 3)
    std::memcpy(&sheet.rgb[i], background, 3);
  const uint8_t ink[3] = {40, 32, 30};
  for (size_t i = 0; i < cells.size(); ++i) {
    const int cx = static_cast<int>(i) % columns * cw;
    const int cy = static_cast<int>(i) / columns * (ch + label_h);
    for (int y = 0; y < ch; ++y) {
      std::memcpy(&sheet.rgb[(static_cast<size_t>(cy + y) * static_cast<size_t>(sheet.width) +
                              static_cast<size_t>(cx)) *
                             3],
                  &cells[i].rgb[static_cast<size_t>(y) * static_cast<size_t>(cw) * 3],
                  static_cast<size_t>(cw) * 3);
    }
    if (i < labels.size()) {
      drawText(sheet, cx + (cw - textWidth(labels[i], scale)) / 2, cy + ch + 3, labels[i], scale,
               ink);
    }
  }
  return sheet;
}

}  // namespace toon::render
