// Time elapsed since a moment on the steady clock, for the figures turns and benchmarks report.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>

namespace toon::base {

inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline double msSince(std::chrono::steady_clock::time_point start) {
  return 1000.0 * secondsSince(start);
}

}  // namespace toon::base
