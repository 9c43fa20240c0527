// The .fap reader with its fast paths switchable, for the reference-vs-fast tests (private).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string_view>

#include "toon/base/result.h"
#include "toon/fap/stream.h"

namespace toon::fap::detail {

// parseFap, with the one-pass scans of mask and value lines on (fast) or off (only the careful
// token-by-token reader, the reference). Both give the same result for every input.
base::Result<Stream> parseFapWith(std::string_view text, std::string_view file, bool fast);

}  // namespace toon::fap::detail
