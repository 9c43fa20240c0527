// libFuzzer target for the .fap reader: never crash; the fast and the careful reader agree on every
// input; whatever parses writes back and parses to the same stream.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fap_parser.h"  // private: the reader with its fast paths off
#include "toon/fap/fap_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto stream = toon::fap::parseFap(text, "fuzz.fap");
  auto reference = toon::fap::detail::parseFapWith(text, "fuzz.fap", false);
  if (stream.ok() != reference.ok()) std::abort();
  if (stream.ok() && !(stream.value() == reference.value())) std::abort();
  if (!stream.ok() && stream.error().text() != reference.error().text()) std::abort();
  if (!stream) {
    // An error always says where.
    if (stream.error().line < 1 || stream.error().column < 1 || stream.error().message.empty()) {
      std::abort();
    }
    return 0;
  }
  const std::string written = toon::fap::fapText(stream.value());
  auto again = toon::fap::parseFap(written, "again.fap");
  if (!again || !(again.value() == stream.value())) std::abort();
  if (toon::fap::fapText(again.value()) != written) std::abort();
  return 0;
}
