// Floating-point text in fixed notation without std::from_chars/std::to_chars for double, which
// the libc++ of Debian's emscripten (3.1.6) lacks: the WebAssembly build of fap/, faces/ and the
// animator reads and writes numbers through these. Native builds use the standard's functions;
// the portable versions beside them are what WebAssembly runs, and a test holds both to agree.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <charconv>
#include <string>

namespace toon::base {

// Reads a number in fixed notation from [first, last) as std::from_chars(first, last, v,
// std::chars_format::fixed) does: an optional '-', then digits with at most one '.' (at least
// one digit), or inf, infinity, nan or nan(chars) in any case; no '+', no exponent, no spaces.
// ptr is past what was read (first where nothing was); ec is invalid_argument where no number
// starts there, result_out_of_range where it overflows a double or underflows to zero (v is then
// left as it was; subnormal numbers are read). A
// caller that wants finite numbers checks std::isfinite.
std::from_chars_result fromCharsFixed(const char* first, const char* last, double& v);

// The shortest text in fixed notation (no exponent) that fromCharsFixed reads back as exactly v,
// as std::to_chars(…, v, std::chars_format::fixed) writes it for |v| < 2^53 ("-0", "inf", "nan"
// as it writes them). Appended to `out`.
void appendFixed(std::string& out, double v);

namespace detail {
// The portable versions, without the standard's floating-point <charconv> (what WebAssembly
// runs); public so that the native test compares them with the standard's.
std::from_chars_result fromCharsFixedPortable(const char* first, const char* last, double& v);
void appendFixedPortable(std::string& out, double v);
}  // namespace detail

}  // namespace toon::base
