// SPDX-License-Identifier: GPL-3.0-or-later
#include "date_time.h"

#include <array>
#include <cstdio>
#include <tuple>

#include "text.h"

namespace toon::dialog {
namespace {

constexpr std::array<const char*, 12> kMonths = {"January",   "February", "March",    "April",
                                                 "May",       "June",     "July",     "August",
                                                 "September", "October",  "November", "December"};
constexpr std::array<const char*, 7> kDays = {"Sunday",   "Monday", "Tuesday", "Wednesday",
                                              "Thursday", "Friday", "Saturday"};

bool isLetter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// `v` with at least `width` digits (Java pads numbers to the run's length).
std::string padded(long long v, size_t width) {
  std::string digits = std::to_string(v < 0 ? -v : v);
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return v < 0 ? "-" + digits : digits;
}

// A name, full for a run of 4 or more letters, its first three letters for fewer.
std::string named(const char* name, size_t run) {
  const std::string s(name);
  return run >= 4 ? s : s.substr(0, 3);
}

std::string field(const std::tm& t, char letter, size_t run) {
  const int hour = t.tm_hour;
  switch (letter) {
    case 'G':
      return t.tm_year >= -1900 ? "AD" : "BC";
    case 'y':
    case 'Y':
      return run == 2 ? padded((t.tm_year + 1900) % 100, 2) : padded(t.tm_year + 1900, run);
    case 'M':
    case 'L':
      if (run >= 3) return named(kMonths[static_cast<size_t>(t.tm_mon % 12)], run);
      return padded(t.tm_mon + 1, run);
    case 'd':
      return padded(t.tm_mday, run);
    case 'D':
      return padded(t.tm_yday + 1, run);
    case 'F':
      return padded((t.tm_mday - 1) / 7 + 1, run);
    case 'E':
      return named(kDays[static_cast<size_t>(t.tm_wday % 7)], run);
    case 'u':
      return padded(t.tm_wday == 0 ? 7 : t.tm_wday, run);
    case 'a':
      return hour < 12 ? "AM" : "PM";
    case 'H':
      return padded(hour, run);
    case 'k':
      return padded(hour == 0 ? 24 : hour, run);
    case 'K':
      return padded(hour % 12, run);
    case 'h':
      return padded(hour % 12 == 0 ? 12 : hour % 12, run);
    case 'm':
      return padded(t.tm_min, run);
    case 's':
      return padded(t.tm_sec, run);
    case 'S':
      return padded(0, run);  // std::tm holds no milliseconds
    case 'w':
      return padded((t.tm_yday + 7 - (t.tm_wday + 6) % 7) / 7, run);
    case 'z':
    case 'Z':
    case 'X': {
      char buf[64];
      const size_t n = std::strftime(buf, sizeof buf, letter == 'z' ? "%Z" : "%z", &t);
      return std::string(buf, n);
    }
    default:
      return std::string(run, letter);  // Java refuses other letters; keep them as written
  }
}

// Reads a 'quoted' literal starting at f[i] (a quote); returns it and moves i past it.
std::string quoted(std::string_view f, size_t& i) {
  std::string out;
  if (i + 1 < f.size() && f[i + 1] == '\'') {  // '' is a quote
    i += 2;
    return "'";
  }
  for (++i; i < f.size(); ++i) {
    if (f[i] != '\'') {
      out += f[i];
    } else if (i + 1 < f.size() && f[i + 1] == '\'') {
      out += '\'';
      ++i;
    } else {
      ++i;
      return out;
    }
  }
  return out;
}

// Days since 1970-01-01 of a proleptic Gregorian date (Howard Hinnant's days_from_civil).
long long daysFromCivil(long long y, long long m, long long d) {
  y -= m <= 2 ? 1 : 0;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const long long yoe = y - era * 400;
  const long long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

long long wallSeconds(const std::tm& t) {
  return daysFromCivil(t.tm_year + 1900LL, t.tm_mon + 1LL, t.tm_mday) * 86400 + t.tm_hour * 3600LL +
         t.tm_min * 60LL + t.tm_sec;
}

// Whole calendar months from a to b, a ≤ b: a month counts once its day and time are reached.
long long monthsBetween(const std::tm& a, const std::tm& b) {
  long long months = (b.tm_year - a.tm_year) * 12LL + (b.tm_mon - a.tm_mon);
  if (std::tie(b.tm_mday, b.tm_hour, b.tm_min, b.tm_sec) <
      std::tie(a.tm_mday, a.tm_hour, a.tm_min, a.tm_sec)) {
    --months;
  }
  return months;
}

}  // namespace

std::string javaDate(const std::tm& t, std::string_view f) {
  std::string out;
  for (size_t i = 0; i < f.size();) {
    const char c = f[i];
    if (c == '\'') {
      out += quoted(f, i);
    } else if (isLetter(c)) {
      size_t run = 1;
      while (i + run < f.size() && f[i + run] == c)
        ++run;
      out += field(t, c, std::min<size_t>(run, 16));
      i += run;
    } else {
      out += c;
      ++i;
    }
  }
  return out;
}

std::optional<std::string> strptimeFormat(std::string_view f) {
  std::string out;
  auto literal = [&](std::string_view s) {
    for (char ch : s)
      out += ch == '%' ? std::string("%%") : std::string(1, ch);
  };
  for (size_t i = 0; i < f.size();) {
    const char c = f[i];
    if (c == '\'') {
      literal(quoted(f, i));
      continue;
    }
    if (!isLetter(c)) {
      literal(std::string_view(&f[i], 1));
      ++i;
      continue;
    }
    size_t run = 1;
    while (i + run < f.size() && f[i + run] == c)
      ++run;
    i += run;
    switch (c) {
      case 'y':
      case 'Y':
        out += run == 2 ? "%y" : "%Y";
        break;
      case 'M':
      case 'L':
        out += run >= 3 ? "%b" : "%m";  // %b reads full and short names
        break;
      case 'd':
        out += "%d";
        break;
      case 'D':
        out += "%j";
        break;
      case 'E':
        out += "%a";
        break;
      case 'a':
        out += "%p";
        break;
      case 'H':
      case 'k':
        out += "%H";
        break;
      case 'h':
      case 'K':
        out += "%I";
        break;
      case 'm':
        out += "%M";
        break;
      case 's':
        out += "%S";
        break;
      case 'z':
      case 'Z':
      case 'X':
        out += "%z";
        break;
      default:
        return std::nullopt;
    }
  }
  return out;
}

std::optional<std::tm> parsedTime(const std::string& value, const std::string& format) {
  std::tm t{};
  t.tm_mday = 1;
  const char* end = strptime(value.c_str(), format.c_str(), &t);
  if (end == nullptr) return std::nullopt;
  while (*end != '\0' && text::isBlank(*end))
    ++end;
  if (*end != '\0') return std::nullopt;
  return t;
}

long long calendarInterval(const std::tm& from, const std::tm& to, std::string_view style) {
  if (style == "months" || style == "years") {
    const bool back = wallSeconds(to) < wallSeconds(from);
    const long long months = back ? -monthsBetween(to, from) : monthsBetween(from, to);
    return style == "years" ? months / 12 : months;  // truncated toward zero either way
  }
  const long long seconds = wallSeconds(to) - wallSeconds(from);
  const long long unit = style == "weeks"     ? 7 * 86400LL
                         : style == "hours"   ? 3600
                         : style == "minutes" ? 60
                         : style == "seconds" ? 1
                                              : 86400;
  return seconds / unit;
}

}  // namespace toon::dialog
