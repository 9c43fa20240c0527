// Benchmark helpers: every figure is a ratio against a baseline measured in the same run.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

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

// The p-quantile (0..1) of some figures: the value at rank p × (n − 1) once sorted; 0 for none.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

// Keeps the compiler from dropping a computed value.
template <class T>
inline void keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

// What a benchmark reports: text lines for people, and under --json one object of its named
// figures instead ({"bench": "fap", "figures": {"readfap_mb_per_s": 512.3, ...}}), printed when
// the report ends.
class BenchReport {
 public:
  explicit BenchReport(std::string bench);
  ~BenchReport();
  BenchReport(const BenchReport&) = delete;
  BenchReport& operator=(const BenchReport&) = delete;

  // A line of the text report, printf-style; nothing under --json.
  [[gnu::format(printf, 2, 3)]] void line(const char* format, ...);
  // A figure under its key (lower case, its unit in the name: "pip_deform_ns_per_vertex").
  void figure(const std::string& key, double value);

 private:
  std::string bench_;
  std::vector<std::pair<std::string, double>> figures_;
};

// A key made of words: lower case, every run of other characters one '_' ("ALICE load ms" →
// "alice_load_ms").
std::string figureKey(const std::string& words);

int benchFap(Args& args);
int benchDeform(Args& args);
int benchDialog(Args& args);
int benchRender(Args& args);
int benchSpeech(Args& args);
int benchChat(Args& args);
int benchServe(Args& args);
int benchVideo(Args& args);

}  // namespace toon::cli
