// Viseme weights over time: what lip-sync makes from timed phonemes and the speech layer plays.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "toon/fap/viseme.h"

namespace toon::fap {

// Viseme weights at a time; between keys they interpolate linearly.
struct VisemeKey {
  double time = 0.0;                         // seconds
  std::array<float, kVisemeCount> weight{};  // per MPEG-4 viseme, summing to at most 1
};

// A viseme track, keys in increasing time.
struct VisemeTrack {
  std::vector<VisemeKey> keys;
};

}  // namespace toon::fap
