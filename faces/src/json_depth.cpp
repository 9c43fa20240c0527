// SPDX-License-Identifier: GPL-3.0-or-later
#include "json_depth.h"

namespace toon::face {

std::optional<JsonTooDeep> jsonTooDeep(std::string_view json, int max_depth) {
  int depth = 0;
  bool in_string = false;
  int line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '\n') {
      ++line;
      line_start = i + 1;
      continue;
    }
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped byte, whatever it is, does not end the string
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return JsonTooDeep{i, line, static_cast<int>(i - line_start) + 1};
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace toon::face
