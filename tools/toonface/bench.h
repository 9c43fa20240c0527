// Benchmark helpers: every figure is a ratio against a baseline measured in the same run.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>
#include <functional>

#include "args.h"

namespace toon::cli {

// Seconds of the fastest of `runs` calls of `work`.
inline double bestSeconds(int runs, const std::function<void()>& work) {
  double best = 1e300;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    best = std::min(best, took.count());
  }
  return best;
}

// Keeps the compiler from dropping a computed value.
template <class T>
inline void keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

int benchFap(Args& args);
int benchDeform(Args& args);
int benchDialog(Args& args);
int benchRender(Args& args);
int benchSpeech(Args& args);
int benchChat(Args& args);

}  // namespace toon::cli
