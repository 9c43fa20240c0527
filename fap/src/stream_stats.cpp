// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/stream_stats.h"

#include <algorithm>

namespace toon::fap {

StreamStats streamStats(const Stream& stream) {
  StreamStats s;
  for (const Frame& f : stream.frames) {
    for (size_t i = 2; i < kFapCount; ++i) {
      if (!f.mask[i]) continue;
      s.faps[i].min = std::min(s.faps[i].min, f.values[i]);
      s.faps[i].max = std::max(s.faps[i].max, f.values[i]);
      ++s.faps[i].frames;
    }
    if (f.viseme.blend > 0) ++s.viseme_frames[f.viseme.select1];
    if (f.viseme.blend < kBlendMax) ++s.viseme_frames[f.viseme.select2];
    if (f.expression.intensity1 > 0) ++s.expression_frames[f.expression.select1];
    if (f.expression.intensity2 > 0) ++s.expression_frames[f.expression.select2];
  }
  for (size_t i = 2; i < kFapCount; ++i)
    s.low_level_used += s.faps[i].frames > 0 ? 1 : 0;
  return s;
}

}  // namespace toon::fap
