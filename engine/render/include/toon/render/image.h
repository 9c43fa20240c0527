// RGB pictures on the CPU: labels drawn with stb_easy_font, contact sheets of rendered cells.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "toon/base/result.h"

namespace toon::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // width × height × 3, top row first
};

enum class ImageFormat {
  png,   // .png, and "-" (standard output)
  jpeg,  // .jpg or .jpeg
};

// The format a picture written to `path` gets, by its extension (case-insensitive); any other
// name is an error naming the supported ones.
base::Result<ImageFormat> imageFormat(const std::string& path);

// Writes the picture as PNG or JPEG by the extension of `path` (imageFormat; atomically), or as
// PNG to standard output where `path` is "-".
base::Status writeImage(const std::string& path, const Image& image);

// Writes the picture in `format` whatever the name of `path` (atomically; standard output where
// `path` is "-"): for writers that choose the format themselves, as a video's PNG frames.
base::Status writeImage(const std::string& path, const Image& image, ImageFormat format);

// Draws ASCII text with its top-left corner at (x, y), each font pixel `scale` pixels wide, clipped
// to the image.
void drawText(Image& image, int x, int y, std::string_view text, int scale, const uint8_t color[3]);

// The width in pixels of text drawn at `scale`.
int textWidth(std::string_view text, int scale);

// Cells (all one size) laid out `columns` to a row on a background, each with its label centred
// under it.
Image contactSheet(const std::vector<Image>& cells, const std::vector<std::string>& labels,
                   int columns, const uint8_t background[3]);

}  // namespace toon::render
