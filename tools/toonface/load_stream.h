// Loading and saving a FAP stream by file extension (.fap or .expr), or "-" for standard input and
// output, for the subcommands.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>

#include "toon/fap/result.h"
#include "toon/fap/stream.h"

namespace toon::cli {

enum class StreamFormat { fap, expression_lines, unknown };

// The format a path's extension names ("-" is unknown: its format comes from its content).
StreamFormat streamFormat(const std::string& path);

// The format of stream text: expression lines where the first line that is not blank or a
// comment holds 68 or more words, else .fap (whose first line is a short header).
StreamFormat sniffedFormat(std::string_view text);

struct LoadedStream {
  fap::Stream stream;
  StreamFormat format = StreamFormat::unknown;  // what it was read as
};

// Reads a .fap file, or an .expr file as frames at `fps`; "-" reads standard input (at most
// 256 MiB) in the format its content shows.
fap::Result<LoadedStream> loadStream(const std::string& path, double fps = 25.0);

// Writes a stream as `format` to a file (atomically) or to standard output ("-").
fap::Status saveStream(const std::string& path, StreamFormat format, const fap::Stream& stream);

}  // namespace toon::cli
