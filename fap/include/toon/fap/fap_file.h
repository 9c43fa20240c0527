// Reading and writing MPEG-4 ASCII FAP files (.fap), the format Xface, Greta and the reference
// coder share. The grammar and the dialect rules are in docs/formats.md.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "toon/base/result.h"
#include "toon/fap/stream.h"

namespace toon::fap {

// The most frames a .fap stream may declare (about 300 MB in memory; 11 hours at 25 fps).
inline constexpr int64_t kMaxStreamFrames = 1'000'000;

// Parses .fap text. `file` names the source in errors. Accepts the standard layout (68 mask flags,
// FAP 1 as 4 fields, FAP 2 as 6), Greta's (69 flags, FAP 1 and FAP 2 as one field), CRLF, '#'
// comments and trailing blanks, and a name of several words (Greta's). Unsent FAPs hold their last
// value (see Frame). Fails on the first problem with file:line:column and what was expected.
base::Result<Stream> parseFap(std::string_view text, std::string_view file = "<text>");

// Reads a .fap file with memory bounded by its real content (no line may exceed 64 KiB).
base::Result<Stream> readFap(const std::string& path);

// The standard text of a stream: header, then per frame a 68-flag mask line and a value line with
// the frame number and the sent values. parseFap(fapText(s)) == s for every stream a reader made.
std::string fapText(const Stream& stream);

// Writes fapText(stream) to path atomically (a temporary file, then a rename).
base::Status writeFap(const std::string& path, const Stream& stream);

}  // namespace toon::fap
