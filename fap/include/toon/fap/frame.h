// fap::Frame, one instant of facial animation: 68 FAP values and which of them were sent.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <bitset>
#include <cstdint>

#include "toon/fap/expression.h"
#include "toon/fap/fap_table.h"
#include "toon/fap/viseme.h"

namespace toon::fap {

// One frame. values[i] is FAP i + 1 in its unit (FAPU or AU) for the low-level FAPs 3..68; the
// high-level FAPs live in `viseme` and `expression`, and values[0], values[1] stay 0.
// mask bit i is set where FAP i + 1 was sent in this frame; a reader fills every unsent FAP with
// its last sent value (0, the neutral face, before it was first sent), so values always hold what
// the face shows.
struct Frame {
  std::array<int32_t, kFapCount> values{};
  std::bitset<kFapCount> mask;
  VisemeFap viseme;          // FAP 1
  ExpressionFap expression;  // FAP 2

  friend bool operator==(const Frame&, const Frame&) = default;
};

// The value of a low-level FAP.
inline int32_t value(const Frame& frame, Fap fap) {
  return frame.values[fapIndex(fap)];
}

// Sets a FAP's value and its mask bit.
inline void setValue(Frame& frame, Fap fap, int32_t v) {
  frame.values[fapIndex(fap)] = v;
  frame.mask.set(static_cast<size_t>(fapIndex(fap)));
}

// True where the frame shows the neutral face: every low-level value 0, viseme sil and no
// expression intensity.
bool isNeutral(const Frame& frame);

}  // namespace toon::fap
