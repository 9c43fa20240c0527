// libFuzzer target for the expression-line reader: never crash, and whatever parses writes back and
// parses to the same lines.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "toon/fap/expression_lines.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto lines = toon::fap::parseExpressionLines(text, "fuzz.expr");
  if (!lines) {
    if (lines.error().line < 1 || lines.error().column < 1 || lines.error().message.empty()) {
      std::abort();
    }
    return 0;
  }
  const std::string written = toon::fap::expressionLinesText(lines.value());
  auto again = toon::fap::parseExpressionLines(written, "again.expr");
  if (!again || !(again.value() == lines.value())) std::abort();
  if (toon::fap::expressionLinesText(again.value()) != written) std::abort();
  return 0;
}
