// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/anim/fap_source.h"

#include <cstdio>

#include "toon/anim/animation.h"
#include "toon/fap/expression_lines.h"
#include "toon/fap/fap_file.h"

namespace toon::anim {

namespace {

// Standard input larger than this is refused (a .fap of an hour at 25 fps is ~40 MB).
constexpr size_t kMaxStdinBytes = size_t{256} << 20;
constexpr std::string_view kStdinName = "<stdin>";
constexpr std::string_view kAnimationExtension = ".anim";

base::Error unknownFormat(const std::string& path) {
  return base::Error{path, 0, 0, "unknown format: expected a .fap or .expr file, or -"};
}

base::Result<std::string> readStdin() {
  std::string text;
  char buf[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0) {
    if (text.size() + n > kMaxStdinBytes) {
      return base::Error{std::string(kStdinName), 0, 0, "more than 256 MiB on standard input"};
    }
    text.append(buf, n);
  }
  if (std::ferror(stdin) != 0) {
    return base::Error{std::string(kStdinName), 0, 0, "cannot read standard input"};
  }
  return text;
}

}  // namespace

FapSourceFormat fapSourceFormat(const std::string& path) {
  if (path.ends_with(".fap")) return FapSourceFormat::fap;
  if (path.ends_with(fap::kExpressionLinesExtension)) return FapSourceFormat::expression_lines;
  if (path.ends_with(kAnimationExtension)) return FapSourceFormat::animation;
  return FapSourceFormat::unknown;
}

FapSourceFormat sniffedFormat(std::string_view text) {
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
    return words >= 68 ? FapSourceFormat::expression_lines : FapSourceFormat::fap;
  }
  return FapSourceFormat::fap;
}

base::Result<FapStream> parseFapStream(std::string_view text, std::string_view name, double fps) {
  FapStream loaded;
  loaded.format = sniffedFormat(text);
  if (loaded.format == FapSourceFormat::fap) {
    auto s = fap::parseFap(text, name);
    if (!s) return s.error();
    loaded.stream = std::move(s.value());
    return loaded;
  }
  auto lines = fap::parseExpressionLines(text, name);
  if (!lines) return lines.error();
  loaded.stream = fap::toStream(lines.value(), fps);
  return loaded;
}

base::Result<FapStream> readFapStream(const std::string& path, double fps) {
  if (path == "-") {
    auto in = readStdin();
    if (!in) return in.error();
    return parseFapStream(in.value(), kStdinName, fps);
  }
  FapStream loaded;
  loaded.format = fapSourceFormat(path);
  switch (loaded.format) {
    case FapSourceFormat::fap: {
      auto s = fap::readFap(path);
      if (!s) return s.error();
      loaded.stream = std::move(s.value());
      return loaded;
    }
    case FapSourceFormat::expression_lines: {
      auto lines = fap::readExpressionLines(path);
      if (!lines) return lines.error();
      loaded.stream = fap::toStream(lines.value(), fps);
      return loaded;
    }
    case FapSourceFormat::animation:
    case FapSourceFormat::unknown:
      break;
  }
  return unknownFormat(path);
}

base::Result<FapSource> readFapSource(const std::string& path, double fps) {
  FapSource loaded;
  if (path != "-" && fapSourceFormat(path) == FapSourceFormat::animation) {
    auto a = readAnimation(path);
    if (!a) return a.error();
    loaded.source = std::move(a.value());
    loaded.format = FapSourceFormat::animation;
    return loaded;
  }
  auto stream = readFapStream(path, fps);
  if (!stream) return stream.error();
  loaded.format = stream.value().format;
  fap::Stream& s = stream.value().stream;
  if (loaded.format == FapSourceFormat::expression_lines && s.frames.size() == 1) {
    loaded.source = s.frames[0];  // one expression: held
  } else {
    loaded.source = std::move(s);
  }
  return loaded;
}

base::Status writeFapStream(const std::string& path, FapSourceFormat format,
                            const fap::Stream& stream) {
  if (path == "-") {
    std::string text;
    if (format == FapSourceFormat::fap) text = fap::fapText(stream);
    if (format == FapSourceFormat::expression_lines) {
      text = fap::expressionLinesText(fap::toExpressionLines(stream));
    }
    if (text.empty()) return unknownFormat(path);
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() ||
        std::fflush(stdout) != 0) {
      return base::Error{"<stdout>", 0, 0, "cannot write to standard output"};
    }
    return base::Ok{};
  }
  switch (format) {
    case FapSourceFormat::fap:
      return fap::writeFap(path, stream);
    case FapSourceFormat::expression_lines:
      return fap::writeExpressionLines(path, fap::toExpressionLines(stream));
    case FapSourceFormat::animation:
    case FapSourceFormat::unknown:
      break;
  }
  return unknownFormat(path);
}

}  // namespace toon::anim
