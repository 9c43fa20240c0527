// Reading lines a person types (standard input) without letting one endless line grow without
// bound.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <istream>
#include <string>

namespace toon::base {

enum class LineRead {
  line,  // a whole line, its newline removed (as std::getline)
  cut,   // a line longer than the cap: its first `max_bytes` bytes; the rest was read and dropped
  end,   // the input ended with nothing more to read
};

// Reads the next line of `in` into `line`, keeping at most `max_bytes` of it. A last line without
// a newline still counts as a line.
LineRead readLineBounded(std::istream& in, std::string& line, size_t max_bytes);

}  // namespace toon::base
