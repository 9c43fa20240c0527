// SPDX-License-Identifier: GPL-3.0-or-later
#include "decode_image.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#include <stb/stb_image.h>

namespace toon::render {

base::Result<DecodedImage> decodeImage(const std::vector<unsigned char>& bytes) {
  if (bytes.empty() || bytes.size() > (1u << 30)) return base::plainError("no image data");
  int w = 0, h = 0, channels = 0;
  stbi_uc* data =
      stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &channels, 4);
  if (data == nullptr) return base::plainError(stbi_failure_reason());
  DecodedImage out;
  out.width = w;
  out.height = h;
  out.rgba.assign(data, data + static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  stbi_image_free(data);
  // GL's first row is the bottom one; glTF's texture coordinates have v = 0 at the top, so the
  // rows go up as they are (no flip).
  return out;
}

}  // namespace toon::render
