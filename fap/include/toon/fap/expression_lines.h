// Expression lines (Tinky's format, extension .expr): one expression or frame per line as 68
// integers, FAP 1 and FAP 2 packed into one integer each. The format is in docs/formats.md.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "toon/base/result.h"
#include "toon/fap/stream.h"

namespace toon::fap {

inline constexpr std::string_view kExpressionLinesExtension = ".expr";

// The most lines an expression file may hold (each about 300 bytes in memory: 300 MB at the cap;
// 11 hours of frames at 25 fps). A file with more is refused at the first line past the cap.
inline constexpr size_t kMaxExpressionLines = 1'000'000;

// One line: the frame (every FAP sent, so the mask is full) and an optional label, the text of a
// trailing "# label" comment.
struct ExpressionLine {
  Frame frame;
  std::string label;
  friend bool operator==(const ExpressionLine&, const ExpressionLine&) = default;
};

// One line of an expression file, written FILE or FILE#LABEL (animation keys, toonface shot).
struct ExpressionRef {
  std::string file;
  std::string label;  // empty: the file's first line
};

// Splits FILE#LABEL at its first '#'.
ExpressionRef parseExpressionRef(std::string_view text);

// The line labelled `label` (the first line where `label` is empty), or nullptr where none is.
const ExpressionLine* findExpression(const std::vector<ExpressionLine>& lines,
                                     std::string_view label);

// Parses expression-line text; `file` names the source in errors. Blank lines and lines starting
// with '#' are skipped. Fails on the first problem with file:line:column and what was expected,
// and at the first line past `max_lines`.
base::Result<std::vector<ExpressionLine>> parseExpressionLines(
    std::string_view text, std::string_view file = "<text>",
    size_t max_lines = kMaxExpressionLines);

// Reads an expression-line file: no line over 64 KiB, at most `max_lines` lines.
base::Result<std::vector<ExpressionLine>> readExpressionLines(
    const std::string& path, size_t max_lines = kMaxExpressionLines);

// The text of expression lines, one per entry: 68 integers separated by single spaces, then
// "  # label" where there is a label. parseExpressionLines(expressionLinesText(l)) == l.
std::string expressionLinesText(const std::vector<ExpressionLine>& lines);

// Writes expressionLinesText(lines) to path atomically.
base::Status writeExpressionLines(const std::string& path,
                                  const std::vector<ExpressionLine>& lines);

// The frames of a stream as expression lines (labels empty).
std::vector<ExpressionLine> toExpressionLines(const Stream& stream);

// Expression lines as a stream at `fps`. Each frame's mask holds the FAPs that differ from the
// previous frame (from neutral for the first), which the hold rule turns back into the same values.
Stream toStream(const std::vector<ExpressionLine>& lines, double fps);

}  // namespace toon::fap
