// SPDX-License-Identifier: GPL-3.0-or-later
#include "load_stream.h"

#include "toon/fap/expression_lines.h"
#include "toon/fap/fap_file.h"

namespace toon::cli {

namespace {
fap::Error unknownFormat(const std::string& path) {
  return fap::Error{path, 0, 0, "unknown format: expected a .fap or .expr file"};
}
}  // namespace

StreamFormat streamFormat(const std::string& path) {
  if (path.ends_with(".fap")) return StreamFormat::fap;
  if (path.ends_with(fap::kExpressionLinesExtension)) return StreamFormat::expression_lines;
  return StreamFormat::unknown;
}

fap::Result<fap::Stream> loadStream(const std::string& path, double fps) {
  switch (streamFormat(path)) {
    case StreamFormat::fap:
      return fap::readFap(path);
    case StreamFormat::expression_lines: {
      auto lines = fap::readExpressionLines(path);
      if (!lines) return lines.error();
      fap::Stream stream = fap::toStream(lines.value(), fps);
      return stream;
    }
    case StreamFormat::unknown:
      break;
  }
  return unknownFormat(path);
}

fap::Status saveStream(const std::string& path, const fap::Stream& stream) {
  switch (streamFormat(path)) {
    case StreamFormat::fap:
      return fap::writeFap(path, stream);
    case StreamFormat::expression_lines:
      return fap::writeExpressionLines(path, fap::toExpressionLines(stream));
    case StreamFormat::unknown:
      break;
  }
  return unknownFormat(path);
}

}  // namespace toon::cli
