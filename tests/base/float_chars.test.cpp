// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/base/float_chars.h"

#include <doctest/doctest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

using toon::base::appendFixed;
using toon::base::fromCharsFixed;
namespace detail = toon::base::detail;

namespace {

std::string standardFixed(double v) {
  char buf[400];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  REQUIRE(ec == std::errc());
  return std::string(buf, p);
}

std::string portableFixed(double v) {
  std::string out;
  detail::appendFixedPortable(out, v);
  return out;
}

// Doubles a format might write: small integers, fractions, frame rates, times, random bits.
std::vector<double> samples() {
  std::vector<double> out = {0.0,
                             -0.0,
                             1.0,
                             -1.0,
                             0.5,
                             0.1,
                             0.2,
                             0.3,
                             25.0,
                             29.97,
                             30000.0 / 1001.0,
                             1.0 / 3.0,
                             2.0 / 3.0,
                             1e-7,
                             123.456,
                             3600,
                             1e15,
                             9007199254740991.0,
                             0.04,
                             1e-300,
                             4.9e-324};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 3000; ++i)
    out.push_back(unit(rng) * std::pow(10.0, i % 12 - 4));
  for (int i = 0; i < 2000; ++i) {
    // Any finite double below 2^53 in magnitude, from its bits.
    const double d = std::bit_cast<double>(rng());
    if (std::isfinite(d) && std::fabs(d) < 9007199254740992.0) out.push_back(d);
  }
  return out;
}

}  // namespace

TEST_CASE("appendFixed: the portable writer writes what std::to_chars writes, below 2^53") {
  int checked = 0;
  for (double v : samples()) {
    INFO("v = ", standardFixed(v));
    CHECK(portableFixed(v) == standardFixed(v));
    std::string native;
    appendFixed(native, v);
    CHECK(native == standardFixed(v));
    ++checked;
  }
  CHECK(checked > 4000);
}

TEST_CASE("appendFixed: beyond 2^53 and the specials, the portable text reads back exactly") {
  for (double v : {1e23, 1152921504606846976.0, 1.7976931348623157e308, -3e300}) {
    const std::string text = portableFixed(v);
    CHECK(text.find_first_not_of("-0123456789.") == std::string::npos);
    double back = 0;
    auto [p, ec] =
        std::from_chars(text.data(), text.data() + text.size(), back, std::chars_format::fixed);
    CHECK(ec == std::errc());
    CHECK(p == text.data() + text.size());
    CHECK(back == v);
  }
  CHECK(portableFixed(INFINITY) == standardFixed(INFINITY));
  CHECK(portableFixed(-INFINITY) == standardFixed(-INFINITY));
  CHECK(portableFixed(NAN) == standardFixed(NAN));
  std::string appended = "fps ";
  detail::appendFixedPortable(appended, 25.0);
  CHECK(appended == "fps 25");
}

TEST_CASE("fromCharsFixed: the portable reader reads and refuses what std::from_chars does") {
  std::vector<std::string> tokens = {"0",
                                     "-0",
                                     "1",
                                     "25",
                                     "29.97",
                                     "-1.5",
                                     ".5",
                                     "-.5",
                                     "5.",
                                     "007",
                                     "1.2.3",
                                     "12abc",
                                     "",
                                     "-",
                                     ".",
                                     "-.",
                                     "+1",
                                     "1e5",
                                     "1E5",
                                     "inf",
                                     "nan",
                                     "-inf",
                                     " 1",
                                     "1 ",
                                     "0x10",
                                     "1,5",
                                     "..5",
                                     "1e",
                                     "INF",
                                     "Infinity",
                                     "-infinity",
                                     "infinit",
                                     "NaN",
                                     "nan()",
                                     "nan(1_a)",
                                     "nan(",
                                     "nanx",
                                     "3600.000000000000000000001",
                                     "1" + std::string(400, '0'),
                                     "0." + std::string(300, '0') + "1",
                                     "123456789012345678901234567890.5",
                                     "0." + std::string(322, '0') + "5",
                                     "0." + std::string(323, '0') + "2",
                                     "0." + std::string(400, '0') + "1",
                                     "-0." + std::string(400, '0') + "1",
                                     "0." + std::string(400, '0'),
                                     std::string(400, '9'),
                                     "-" + std::string(400, '9')};
  for (double v : samples())
    tokens.push_back(standardFixed(v));
  for (const std::string& t : tokens) {
    INFO("token '", t, "'");
    const char* b = t.data();
    const char* e = t.data() + t.size();
    double want = -42, got = -42, native = -42;
    auto s = std::from_chars(b, e, want, std::chars_format::fixed);
    auto r = detail::fromCharsFixedPortable(b, e, got);
    auto n = fromCharsFixed(b, e, native);
    CHECK(r.ec == s.ec);
    CHECK(n.ec == s.ec);
    if (s.ec != std::errc::invalid_argument) {
      CHECK(r.ptr == s.ptr);
      CHECK(n.ptr == s.ptr);
    }
    if (s.ec == std::errc()) {
      CHECK(std::bit_cast<uint64_t>(got) == std::bit_cast<uint64_t>(want));
      CHECK(std::bit_cast<uint64_t>(native) == std::bit_cast<uint64_t>(want));
    }
  }
}

TEST_CASE("fromCharsFixed: every text appendFixed writes reads back as its number") {
  for (double v : samples()) {
    std::string text;
    detail::appendFixedPortable(text, v);
    double back = 0;
    auto [p, ec] = detail::fromCharsFixedPortable(text.data(), text.data() + text.size(), back);
    CHECK(ec == std::errc());
    CHECK(p == text.data() + text.size());
    CHECK(std::bit_cast<uint64_t>(back) == std::bit_cast<uint64_t>(v));
  }
}
