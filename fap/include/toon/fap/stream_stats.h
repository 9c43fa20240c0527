// What a FAP stream uses: per FAP its range and how many frames send it, and how many frames show
// each viseme and expression (what `toonface fap info` reports).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "toon/fap/expression.h"
#include "toon/fap/fap_table.h"
#include "toon/fap/stream.h"
#include "toon/fap/viseme.h"

namespace toon::fap {

struct FapRange {
  int32_t min = std::numeric_limits<int32_t>::max();  // in FAPU; meaningful where frames > 0
  int32_t max = std::numeric_limits<int32_t>::min();
  size_t frames = 0;  // frames that send the FAP
};

struct StreamStats {
  std::array<FapRange, kFapCount> faps{};  // index FAP number − 1; 0 and 1 (viseme, expression)
                                           // stay empty: they are counted below
  std::array<size_t, kVisemeCount> viseme_frames{};  // frames showing each with some weight
  std::array<size_t, kExpressionCount> expression_frames{};
  int low_level_used = 0;  // FAPs 3..68 sent in some frame
};

// The statistics of a stream, in one pass over its frames.
StreamStats streamStats(const Stream& stream);

}  // namespace toon::fap
