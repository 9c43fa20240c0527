// Decoding the images glTF materials carry (PNG, JPEG) with stb_image, for textures.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <vector>

#include "toon/base/result.h"

namespace toon::render {

struct DecodedImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width × height × 4, top row first
};

// Decodes encoded image bytes; fails with stb_image's reason.
base::Result<DecodedImage> decodeImage(const std::vector<unsigned char>& bytes);

}  // namespace toon::render
