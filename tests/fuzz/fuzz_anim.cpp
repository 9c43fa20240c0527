// libFuzzer target for the .anim reader: never crash; what parses writes back and parses the same.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "toon/anim/animation.h"

namespace {
toon::base::Result<std::vector<toon::fap::ExpressionLine>> lines(const std::string& path) {
  if (path != "a.expr") return toon::base::Error{path, 0, 0, "no such file"};
  std::string z;
  for (int i = 0; i < 68; ++i)
    z += (i ? " 5" : "0");
  return toon::fap::parseExpressionLines(z + "  # five\n", path);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto a = toon::anim::parseAnimation(text, "fuzz.anim", lines);
  if (!a) {
    if (a.error().line < 1 || a.error().column < 1) std::abort();
    return 0;
  }
  auto again =
      toon::anim::parseAnimation(toon::anim::animationText(a.value()), "again.anim", lines);
  if (!again || !(again.value() == a.value())) std::abort();
  for (double t : {-1.0, 0.0, 0.3, 0.5, 0.99, 1e9})
    toon::anim::sample(a.value(), t * a.value().duration);
  return 0;
}
