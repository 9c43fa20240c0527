// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/expression_lines.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>

#include "toon/base/atomic_file.h"
#include "toon/base/bounded_file.h"
#include "toon/base/text_reader.h"

namespace toon::fap {
namespace {

using base::text::LineSource;
using base::text::Tokens;

// A label is one line of printable text without surrounding blanks.
std::string cleanLabel(std::string_view label) {
  std::string out;
  out.reserve(label.size());
  for (char c : label) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u == 0x7f) ? ' ' : c;
  }
  const size_t first = out.find_first_not_of(' ');
  if (first == std::string::npos) return {};
  const size_t last = out.find_last_not_of(' ');
  return out.substr(first, last - first + 1);
}

base::Result<std::vector<ExpressionLine>> parseLines(LineSource& lines, size_t max_lines) {
  std::vector<ExpressionLine> out;
  const auto table = fapTable();
  while (std::optional<std::string_view> line = lines.next()) {
    if (base::text::isEmptyOrComment(*line)) continue;
    auto fail = [&](int column, std::string message) {
      return base::Error{lines.file(), lines.lineNumber(), column, std::move(message)};
    };
    if (out.size() == max_lines) {
      return fail(1, "more than " + std::to_string(max_lines) +
                         " expression lines; at most that many are read");
    }
    ExpressionLine entry;
    entry.frame.mask.set();
    Tokens tokens(*line);
    int n = 0;
    for (std::string_view t = tokens.next(); !t.empty(); t = tokens.next(), ++n) {
      if (n == kFapCount) {
        return fail(tokens.column(),
                    "expected 68 values and then the end of the line or a "
                    "'# label', found a 69th value " +
                        base::text::quoted(t));
      }
      const std::optional<int64_t> v = base::text::parseInteger(t);
      if (!v) {
        return fail(tokens.column(), "value " + std::to_string(n + 1) + " (" +
                                         std::string(table[static_cast<size_t>(n)].name) +
                                         "): expected an integer, found " + base::text::quoted(t));
      }
      if (n == 0) {
        const std::optional<VisemeFap> viseme = unpackViseme(*v);
        if (!viseme) {
          return fail(tokens.column(),
                      "value 1 (viseme): expected select1 + 100*select2 + 10000*(63-blend) "
                      "[+ 1000000 if def], visemes 0..14, blend 0..63; found " +
                          std::to_string(*v));
        }
        entry.frame.viseme = *viseme;
      } else if (n == 1) {
        const std::optional<ExpressionFap> expression = unpackExpression(*v);
        if (!expression) {
          return fail(tokens.column(),
                      "value 2 (expression): expected select1 + 10*intensity1 + 1000*select2 + "
                      "10000*intensity2 [+ 1000000 init_face] [+ 10000000 def], expressions "
                      "0..6, intensities 0..63; found " +
                          std::to_string(*v));
        }
        entry.frame.expression = *expression;
      } else {
        const FapInfo& info = table[static_cast<size_t>(n)];
        if (*v < -info.limit || *v > info.limit) {
          return fail(tokens.column(), "value " + std::to_string(n + 1) + " (" +
                                           std::string(info.name) + ") must be within ±" +
                                           std::to_string(info.limit) + ", found " +
                                           std::to_string(*v));
        }
        entry.frame.values[static_cast<size_t>(n)] = static_cast<int32_t>(*v);
      }
    }
    if (n < kFapCount) {
      return fail(tokens.column(), "expected 68 values, found " + std::to_string(n));
    }
    entry.label = cleanLabel(tokens.comment());
    out.push_back(std::move(entry));
  }
  if (lines.error()) return *lines.error();
  return out;
}

}  // namespace

base::Result<std::vector<ExpressionLine>> parseExpressionLines(std::string_view text,
                                                               std::string_view file,
                                                               size_t max_lines) {
  LineSource lines(text, file);
  return parseLines(lines, max_lines);
}

base::Result<std::vector<ExpressionLine>> readExpressionLines(const std::string& path,
                                                              size_t max_lines) {
  // A folder or a FIFO is refused here, before a read could fail oddly or wait for a writer.
  auto f = base::openRegularFile(path);
  if (!f) return f.error();
  LineSource lines(f.value().get(), path);
  return parseLines(lines, max_lines);
}

std::string expressionLinesText(const std::vector<ExpressionLine>& lines) {
  std::string out;
  out.reserve(lines.size() * 200);
  char buf[24];
  for (const ExpressionLine& line : lines) {
    for (int i = 0; i < kFapCount; ++i) {
      int32_t v = line.frame.values[static_cast<size_t>(i)];
      if (i == 0) v = packViseme(line.frame.viseme);
      if (i == 1) v = packExpression(line.frame.expression);
      if (i > 0) out += ' ';
      auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
      out.append(buf, p);
    }
    const std::string label = cleanLabel(line.label);
    if (!label.empty()) {
      out += "  # ";
      out += label;
    }
    out += '\n';
  }
  return out;
}

base::Status writeExpressionLines(const std::string& path,
                                  const std::vector<ExpressionLine>& lines) {
  return base::writeFileAtomic(path, expressionLinesText(lines));
}

std::vector<ExpressionLine> toExpressionLines(const Stream& stream) {
  std::vector<ExpressionLine> out;
  out.reserve(stream.frames.size());
  for (const Frame& frame : stream.frames) {
    ExpressionLine line{frame, {}};
    line.frame.mask.set();
    out.push_back(std::move(line));
  }
  return out;
}

Stream toStream(const std::vector<ExpressionLine>& lines, double fps) {
  Stream stream;
  stream.fps = fps;
  stream.frames.reserve(lines.size());
  Frame previous;  // the neutral face the first frame is compared with
  for (const ExpressionLine& line : lines) {
    Frame frame = line.frame;
    frame.mask.reset();
    frame.mask[0] = frame.viseme != previous.viseme;
    frame.mask[1] = frame.expression != previous.expression;
    for (size_t i = 2; i < kFapCount; ++i)
      frame.mask[i] = frame.values[i] != previous.values[i];
    previous = frame;
    stream.frames.push_back(frame);
  }
  return stream;
}

ExpressionRef parseExpressionRef(std::string_view text) {
  const size_t hash = text.find('#');
  if (hash == std::string_view::npos) return {std::string(text), {}};
  return {std::string(text.substr(0, hash)), std::string(text.substr(hash + 1))};
}

const ExpressionLine* findExpression(const std::vector<ExpressionLine>& lines,
                                     std::string_view label) {
  for (const ExpressionLine& l : lines) {
    if (label.empty() || l.label == label) return &l;
  }
  return nullptr;
}

}  // namespace toon::fap
