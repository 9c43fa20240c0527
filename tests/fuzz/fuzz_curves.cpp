// libFuzzer target for the PDE curve-set reader: never crash; what parses writes back and parses
// to the same layout, and its surfaces solve without a crash.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "toon/expr/curve_set.h"
#include "toon/expr/pde_surface.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto set = toon::expr::parseCurveSet(text, "fuzz.curves");
  if (!set) {
    if (set.error().line < 1 || set.error().column < 1) std::abort();
    return 0;
  }
  auto again = toon::expr::parseCurveSet(toon::expr::curveSetText(set.value()), "again.curves");
  if (!again || !toon::expr::sameLayout(again.value(), set.value())) std::abort();
  if (set.value().samples <= 128 && set.value().patches.size() <= 16) {
    toon::expr::PdeSolver solver;
    solver.solve(set.value(), 1);
  }
  return 0;
}
