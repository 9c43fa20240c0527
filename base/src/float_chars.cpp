// Fixed-notation floating-point text: the standard's <charconv> where the library has it, strtod
// and snprintf (in the "C" locale's format) where it does not.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/base/float_chars.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <system_error>

namespace toon::base {

namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// Whether [p, last) starts with `word` (lower case), in any case.
bool startsWithWord(const char* p, const char* last, std::string_view word) {
  if (static_cast<size_t>(last - p) < word.size()) return false;
  for (size_t i = 0; i < word.size(); ++i) {
    const char c = p[i] >= 'A' && p[i] <= 'Z' ? static_cast<char>(p[i] - 'A' + 'a') : p[i];
    if (c != word[i]) return false;
  }
  return true;
}

bool isNanChar(char c) {
  return isDigit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

}  // namespace

std::from_chars_result detail::fromCharsFixedPortable(const char* first, const char* last,
                                                      double& v) {
  // The pattern std::from_chars takes in fixed format, then strtod on exactly those characters.
  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  // "inf", "infinity" and "nan" or "nan(chars)", in any case, as std::from_chars reads them.
  if (startsWithWord(p, last, "inf")) {
    v = negative ? -std::numeric_limits<double>::infinity()
                 : std::numeric_limits<double>::infinity();
    return {p + (startsWithWord(p, last, "infinity") ? 8 : 3), std::errc()};
  }
  if (startsWithWord(p, last, "nan")) {
    p += 3;
    if (p != last && *p == '(') {
      const char* q = p + 1;
      while (q != last && isNanChar(*q))
        ++q;
      if (q != last && *q == ')') p = q + 1;
    }
    v = negative ? -std::numeric_limits<double>::quiet_NaN()
                 : std::numeric_limits<double>::quiet_NaN();
    return {p, std::errc()};
  }
  const char* digits = p;
  while (p != last && isDigit(*p))
    ++p;
  size_t count = static_cast<size_t>(p - digits);
  if (p != last && *p == '.') {
    const char* frac = p + 1;
    const char* q = frac;
    while (q != last && isDigit(*q))
      ++q;
    // A '.' with no digit on either side is no number; "5." reads as 5, and ".5" as 0.5.
    if (count > 0 || q != frac) p = q;
    count += static_cast<size_t>(q - frac);
  }
  if (count == 0) return {first, std::errc::invalid_argument};
  const std::string text(first, p);
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return {first, std::errc::invalid_argument};
  // Beyond a double's range either way (to infinity, or to zero from digits that were not all
  // zero) is out of range, as std::from_chars has it; subnormal numbers are read.
  if (errno == ERANGE && (std::isinf(x) || x == 0.0)) return {p, std::errc::result_out_of_range};
  v = x;
  return {p, std::errc()};
}

void detail::appendFixedPortable(std::string& out, double v) {
  if (std::isnan(v)) {
    out += std::signbit(v) ? "-nan" : "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v < 0 ? "-inf" : "inf";
    return;
  }
  // The fewest digits after the point that read back as v: each try is the closest decimal with
  // that many digits (printf rounds correctly), so the first that reads back is the shortest.
  // 17 significant digits always read back; a double's exact value needs at most 1074 decimals.
  char buf[1100];
  for (int decimals = 0; decimals <= 1074; ++decimals) {
    const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    if (n <= 0 || static_cast<size_t>(n) >= sizeof buf) break;
    if (std::strtod(buf, nullptr) == v) {
      out.append(buf, static_cast<size_t>(n));
      return;
    }
  }
  // Unreachable for finite doubles (%.1074f is exact); kept so that nothing is left unwritten.
  const int n = std::snprintf(buf, sizeof buf, "%.17g", v);
  out.append(buf, static_cast<size_t>(n > 0 ? n : 0));
}

#if defined(__EMSCRIPTEN__)
std::from_chars_result fromCharsFixed(const char* first, const char* last, double& v) {
  return detail::fromCharsFixedPortable(first, last, v);
}

void appendFixed(std::string& out, double v) {
  detail::appendFixedPortable(out, v);
}
#else
std::from_chars_result fromCharsFixed(const char* first, const char* last, double& v) {
  return std::from_chars(first, last, v, std::chars_format::fixed);
}

void appendFixed(std::string& out, double v) {
  char buf[400];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  if (ec != std::errc()) {  // longer than 400 characters: beyond 1e308 or below 1e-300
    detail::appendFixedPortable(out, v);
    return;
  }
  out.append(buf, p);
}
#endif

}  // namespace toon::base
