// libFuzzer target for reading a FAP source from standard input's text (anim::parseFapStream):
// never crash; the format read is the one sniffedFormat names, and it reads as that format's own
// reader reads it. SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "toon/anim/fap_source.h"
#include "toon/fap/expression_lines.h"
#include "toon/fap/fap_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto s = toon::anim::parseFapStream(text, "<stdin>", 25.0);
  const toon::anim::FapSourceFormat format = toon::anim::sniffedFormat(text);
  if (format == toon::anim::FapSourceFormat::fap) {
    auto direct = toon::fap::parseFap(text, "<stdin>");
    if (s.ok() != direct.ok()) std::abort();
    if (s && s.value().stream.frames.size() != direct.value().frames.size()) std::abort();
  } else if (format == toon::anim::FapSourceFormat::expression_lines) {
    auto direct = toon::fap::parseExpressionLines(text, "<stdin>");
    if (s.ok() != direct.ok()) std::abort();
    if (s && s.value().stream.frames.size() != direct.value().size()) std::abort();
  } else {
    std::abort();  // standard input is always read as .fap or as expression lines
  }
  if (s && s.value().format != format) std::abort();
  return 0;
}
