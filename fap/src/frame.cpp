// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/frame.h"

#include "toon/fap/stream.h"

namespace toon::fap {

bool isNeutral(const Frame& frame) {
  for (int32_t v : frame.values) {
    if (v != 0) return false;
  }
  const bool silent_mouth = (frame.viseme.select1 == 0 || frame.viseme.blend == 0) &&
                            (frame.viseme.select2 == 0 || frame.viseme.blend == kBlendMax);
  const bool no_expression = (frame.expression.select1 == 0 || frame.expression.intensity1 == 0) &&
                             (frame.expression.select2 == 0 || frame.expression.intensity2 == 0);
  return silent_mouth && no_expression;
}

double duration(const Stream& stream) {
  return stream.fps > 0 ? static_cast<double>(stream.frames.size()) / stream.fps : 0.0;
}

}  // namespace toon::fap
