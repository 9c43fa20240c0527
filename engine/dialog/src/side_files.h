// Reading the AIML side files: Pandorabots JSON ([["a","b"],…]) and Program AB text (private).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace toon::dialog {

using Rows = std::vector<std::vector<std::string>>;

// Parses a JSON array of arrays of strings. On failure returns nullopt and sets `error` (with the
// 1-based line where it stopped).
std::optional<Rows> parseJsonRows(std::string_view text, std::string& error, int& line);

// Program AB's text forms: one entry a line (sets), "key:value" (maps, properties) or
// "\"from\",\"to\"" (substitutions). Blank lines and lines starting with '#' are skipped.
Rows parseTextRows(std::string_view text, char kind);  // kind: 's' set, 'm' map, 'u' substitution

}  // namespace toon::dialog
