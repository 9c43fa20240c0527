// Loading and saving a FAP stream by file extension (.fap or .expr), for the subcommands.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "toon/fap/result.h"
#include "toon/fap/stream.h"

namespace toon::cli {

enum class StreamFormat { fap, expression_lines, unknown };

// The format a path's extension names.
StreamFormat streamFormat(const std::string& path);

// Reads a .fap file, or an .expr file as frames at `fps`.
fap::Result<fap::Stream> loadStream(const std::string& path, double fps = 25.0);

// Writes a stream as .fap or .expr (one line per frame), atomically.
fap::Status saveStream(const std::string& path, const fap::Stream& stream);

}  // namespace toon::cli
