// A cheap check of how deeply JSON text nests, made before a parser that recurses sees it.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace toon::face {

// Where an array or object opens one level deeper than allowed.
struct JsonTooDeep {
  size_t offset = 0;  // bytes from the start of the text
  int line = 1;       // 1-based
  int column = 1;     // 1-based, in bytes
};

// The first '[' or '{' of `json` (outside strings, whose escapes are followed) that opens nesting
// level max_depth + 1, or nullopt where the text never nests deeper than `max_depth`. Reads the
// bytes once and allocates nothing; it does not check that the text is otherwise valid JSON.
std::optional<JsonTooDeep> jsonTooDeep(std::string_view json, int max_depth);

}  // namespace toon::face
