// SPDX-License-Identifier: GPL-3.0-or-later
#include "load_stream.h"

#include <cstdio>

#include "toon/fap/expression_lines.h"
#include "toon/fap/fap_file.h"

namespace toon::cli {

namespace {

// Standard input larger than this is refused (a .fap of an hour at 25 fps is ~40 MB).
constexpr size_t kMaxStdinBytes = size_t{256} << 20;
constexpr std::string_view kStdinName = "<stdin>";

fap::Error unknownFormat(const std::string& path) {
  return fap::Error{path, 0, 0, "unknown format: expected a .fap or .expr file, or -"};
}

fap::Result<std::string> readStdin() {
  std::string text;
  char buf[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0) {
    if (text.size() + n > kMaxStdinBytes) {
      return fap::Error{std::string(kStdinName), 0, 0, "more than 256 MiB on standard input"};
    }
    text.append(buf, n);
  }
  if (std::ferror(stdin) != 0) {
    return fap::Error{std::string(kStdinName), 0, 0, "cannot read standard input"};
  }
  return text;
}

}  // namespace

StreamFormat streamFormat(const std::string& path) {
  if (path.ends_with(".fap")) return StreamFormat::fap;
  if (path.ends_with(fap::kExpressionLinesExtension)) return StreamFormat::expression_lines;
  return StreamFormat::unknown;
}

StreamFormat sniffedFormat(std::string_view text) {
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    line = line.substr(0, line.find('#'));
    size_t words = 0;
    bool in_word = false;
    for (char c : line) {
      const bool space = c == ' ' || c == '\t' || c == '\r';
      if (!space && !in_word) ++words;
      in_word = !space;
    }
    if (words == 0) continue;
    return words >= 68 ? StreamFormat::expression_lines : StreamFormat::fap;
  }
  return StreamFormat::fap;
}

fap::Result<LoadedStream> loadStream(const std::string& path, double fps) {
  LoadedStream loaded;
  std::string text;
  if (path == "-") {
    auto in = readStdin();
    if (!in) return in.error();
    text = std::move(in.value());
    loaded.format = sniffedFormat(text);
  } else {
    loaded.format = streamFormat(path);
  }
  const std::string_view name = path == "-" ? kStdinName : std::string_view(path);
  switch (loaded.format) {
    case StreamFormat::fap: {
      auto s = path == "-" ? fap::parseFap(text, name) : fap::readFap(path);
      if (!s) return s.error();
      loaded.stream = std::move(s.value());
      return loaded;
    }
    case StreamFormat::expression_lines: {
      auto lines =
          path == "-" ? fap::parseExpressionLines(text, name) : fap::readExpressionLines(path);
      if (!lines) return lines.error();
      loaded.stream = fap::toStream(lines.value(), fps);
      return loaded;
    }
    case StreamFormat::unknown:
      break;
  }
  return unknownFormat(path);
}

fap::Status saveStream(const std::string& path, StreamFormat format, const fap::Stream& stream) {
  if (path == "-") {
    std::string text;
    if (format == StreamFormat::fap) text = fap::fapText(stream);
    if (format == StreamFormat::expression_lines) {
      text = fap::expressionLinesText(fap::toExpressionLines(stream));
    }
    if (text.empty()) return unknownFormat(path);
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() ||
        std::fflush(stdout) != 0) {
      return fap::Error{"<stdout>", 0, 0, "cannot write to standard output"};
    }
    return fap::Ok{};
  }
  switch (format) {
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
