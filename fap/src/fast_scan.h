// One-pass scans of the common, well-formed lines of the FAP text formats (private). Each returns
// "not handled" for anything unusual; the careful token reader then reads the line and explains.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <bitset>
#include <cstdint>
#include <string_view>

#include "toon/fap/fap_table.h"

namespace toon::fap::detail {

// A mask line of 68 or 69 one-digit flags separated by single spaces (trailing blanks allowed).
// False where the line has any other shape.
bool fastMask(std::string_view line, std::bitset<kFapCount>& mask);

// Space-separated integers (an optional '-' then 1 to 8 digits) up to a '#' comment or the end of
// the line, at most `max` of them, into out. The count, or -1 where the line holds anything else
// (tabs, '+', longer numbers, junk, more than `max` numbers, lines over 1 KiB).
int fastIntegers(std::string_view line, int64_t* out, int max);

}  // namespace toon::fap::detail
