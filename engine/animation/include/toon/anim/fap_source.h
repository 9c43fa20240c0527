// Reading "any FAP source" — a .fap stream, expression lines (.expr), a .anim animation, or "-"
// for standard input in the format its content shows — and writing streams: the one place that
// chooses a FAP source's format by its name.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>

#include "toon/anim/animator.h"
#include "toon/base/result.h"
#include "toon/fap/stream.h"

namespace toon::anim {

enum class FapSourceFormat {
  fap,               // .fap: the MPEG-4 ASCII FAP format
  expression_lines,  // .expr: 68 integers per line
  animation,         // .anim: keyframes (docs/animation.md)
  unknown,           // any other name, and "-" (whose format comes from its content)
};

// The format a path's extension names.
FapSourceFormat fapSourceFormat(const std::string& path);

// The format of stream text (standard input): expression lines where the first line that is not
// blank or a comment holds 68 or more words, else .fap (whose first line is a short header).
FapSourceFormat sniffedFormat(std::string_view text);

// A stream as read, with the format it was read as (fap or expression_lines).
struct FapStream {
  fap::Stream stream;
  FapSourceFormat format = FapSourceFormat::unknown;
};

// Reads a stream from stream text (standard input's) in the format sniffedFormat sees; `name`
// names it in errors; expression lines become frames at `fps` (frames per second).
base::Result<FapStream> parseFapStream(std::string_view text, std::string_view name,
                                       double fps = 25.0);

// Reads a .fap file, or an .expr file as frames at `fps`; "-" reads standard input (at most
// 256 MiB, named "<stdin>" in errors) in the format its content shows. Any other name (a .anim
// too) is an error naming the formats read.
base::Result<FapStream> readFapStream(const std::string& path, double fps = 25.0);

// A FAP source as the player plays it.
struct FapSource {
  Source source;  // a fap::Stream, a fap::Frame (one expression line, held) or an Animation
  FapSourceFormat format = FapSourceFormat::unknown;  // what it was read as
};

// Reads any FAP source: a .anim animation (anim::readAnimation), else readFapStream(path, fps),
// where one expression line becomes a held frame and several a stream at `fps`.
base::Result<FapSource> readFapSource(const std::string& path, double fps = 25.0);

// Writes a stream as `format` (fap or expression_lines) to a file, atomically, or to standard
// output ("-").
base::Status writeFapStream(const std::string& path, FapSourceFormat format,
                            const fap::Stream& stream);

}  // namespace toon::anim
