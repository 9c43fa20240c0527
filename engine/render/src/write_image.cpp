// SPDX-License-Identifier: GPL-3.0-or-later
#include <cctype>
#include <cstdio>
#include <string>

#include "toon/base/atomic_file.h"
#include "toon/render/image.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace toon::render {
namespace {

void appendTo(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<size_t>(size));
}

// The quality of JPEG pictures (stb's scale, 1..100): no visible blocks on flat cartoon colours.
constexpr int kJpegQuality = 92;

}  // namespace

base::Result<ImageFormat> imageFormat(const std::string& path) {
  if (path == "-") return ImageFormat::png;
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  std::string ext;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    ext = path.substr(dot + 1);
  }
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "png") return ImageFormat::png;
  if (ext == "jpg" || ext == "jpeg") return ImageFormat::jpeg;
  return base::Error{path, 0, 0,
                     "unknown picture format: give a .png or .jpg name, or - for PNG on standard "
                     "output"};
}

base::Status writeImage(const std::string& path, const Image& image) {
  const auto format = imageFormat(path);
  if (!format) return format.error();
  return writeImage(path, image, format.value());
}

base::Status writeImage(const std::string& path, const Image& image, ImageFormat format) {
  std::string bytes;
  const int ok = format == ImageFormat::png
                     ? stbi_write_png_to_func(appendTo, &bytes, image.width, image.height, 3,
                                              image.rgb.data(), image.width * 3)
                     : stbi_write_jpg_to_func(appendTo, &bytes, image.width, image.height, 3,
                                              image.rgb.data(), kJpegQuality);
  if (ok == 0) return base::Error{path, 0, 0, "encoding the picture failed"};
  if (path == "-") {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() ||
        std::fflush(stdout) != 0) {
      return base::Error{"<stdout>", 0, 0, "cannot write the picture to standard output"};
    }
    return base::Ok{};
  }
  return base::writeFileAtomic(path, bytes);
}

}  // namespace toon::render
