// libFuzzer target for the fixed-notation number reader and writer WebAssembly runs
// (base::detail::fromCharsFixedPortable, appendFixedPortable): on any bytes the portable reader
// reads what std::from_chars reads, to the same place, to the same bits; and what it read the
// portable writer writes so that it reads back exactly, as the standard's writer does below 2^53.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "toon/base/float_chars.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace detail = toon::base::detail;
  const char* first = reinterpret_cast<const char*>(data);
  const char* last = first + size;
  double want = -42, got = -42;
  const auto s = std::from_chars(first, last, want, std::chars_format::fixed);
  const auto r = detail::fromCharsFixedPortable(first, last, got);
  if (r.ec != s.ec) std::abort();
  if (s.ec == std::errc::invalid_argument) return 0;
  if (r.ptr != s.ptr) std::abort();
  if (s.ec != std::errc()) return 0;
  // NaN payloads ("nan(123)") are the library's choice; every other value reads to the same bits.
  if (std::isnan(want) ? !std::isnan(got)
                       : std::bit_cast<uint64_t>(got) != std::bit_cast<uint64_t>(want)) {
    std::abort();
  }
  if (!std::isfinite(got)) return 0;
  std::string text;
  detail::appendFixedPortable(text, got);
  double back = 0;
  const auto b = detail::fromCharsFixedPortable(text.data(), text.data() + text.size(), back);
  if (b.ec != std::errc() || b.ptr != text.data() + text.size()) std::abort();
  if (std::bit_cast<uint64_t>(back) != std::bit_cast<uint64_t>(got)) std::abort();
  if (std::fabs(got) < 9007199254740992.0) {
    char buf[400];
    const auto w = std::to_chars(buf, buf + sizeof buf, got, std::chars_format::fixed);
    if (w.ec == std::errc() && std::string(buf, w.ptr) != text) std::abort();
  }
  return 0;
}
