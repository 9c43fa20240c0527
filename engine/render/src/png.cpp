// SPDX-License-Identifier: GPL-3.0-or-later
#include <string>

#include "toon/fap/file_io.h"
#include "toon/render/renderer.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace toon::render {

fap::Status writePng(const std::string& path, int width, int height,
                     const std::vector<uint8_t>& rgb) {
  std::string bytes;
  auto sink = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<size_t>(size));
  };
  if (stbi_write_png_to_func(sink, &bytes, width, height, 3, rgb.data(), width * 3) == 0) {
    return fap::Error{path, 0, 0, "PNG encoding failed"};
  }
  return fap::writeFileAtomic(path, bytes);
}

}  // namespace toon::render
