// <date> and <interval>: Java SimpleDateFormat patterns (Program AB's jformat) and calendar
// intervals (private).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <ctime>
#include <optional>
#include <string>
#include <string_view>

namespace toon::dialog {

// `t` written with a SimpleDateFormat pattern: a run of one letter is one field ("MMMM" the
// full month name, "MMM" the short one, "MM" two digits, "M" the number), 'quoted' text literal,
// other characters as they are. English names.
std::string javaDate(const std::tm& t, std::string_view pattern);

// The strptime format that reads what `pattern` writes, or nullopt where it holds a letter
// strptime cannot read (e.g. "S" milliseconds, "w" week of year).
std::optional<std::string> strptimeFormat(std::string_view java_pattern);

// `value` read with a strptime format, all of it (blanks aside); nullopt if it does not fit.
std::optional<std::tm> parsedTime(const std::string& value, const std::string& format);

// Whole `style` units (years, months, weeks, days, hours, minutes, seconds; else days) from
// `from` to `to`, by the calendar: months and years count calendar months, a partial one not
// counted; negative when `to` is earlier. The times are read as wall-clock, no time zone.
long long calendarInterval(const std::tm& from, const std::tm& to, std::string_view style);

}  // namespace toon::dialog
