// SPDX-License-Identifier: GPL-3.0-or-later
#include "side_files.h"
#include "toon/base/utf8.h"

#include "text.h"

namespace toon::dialog {

std::optional<Rows> parseJsonRows(std::string_view t, std::string& error, int& line) {
  size_t i = 0;
  line = 1;
  auto skip = [&] {
    while (i < t.size() &&
           (text::isBlank(t[i]) || static_cast<unsigned char>(t[i]) == 0xef ||
            static_cast<unsigned char>(t[i]) == 0xbb || static_cast<unsigned char>(t[i]) == 0xbf)) {
      if (t[i] == '\n') ++line;
      ++i;
    }
  };
  auto expect = [&](char c) {
    skip();
    if (i < t.size() && t[i] == c) {
      ++i;
      return true;
    }
    error = std::string("expected '") + c + "'";
    return false;
  };
  auto string = [&](std::string& out) {
    skip();
    if (i >= t.size() || t[i] != '"') {
      error = "expected a string";
      return false;
    }
    ++i;
    while (i < t.size() && t[i] != '"') {
      if (t[i] == '\n') ++line;
      if (t[i] == '\\' && i + 1 < t.size()) {
        const char e = t[++i];
        switch (e) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'u': {
            if (i + 4 >= t.size()) {
              error = "bad \\u escape";
              return false;
            }
            unsigned cp = 0;
            for (int k = 1; k <= 4; ++k) {
              const char h = t[i + static_cast<size_t>(k)];
              cp = cp * 16 + static_cast<unsigned>(h >= 'a'   ? h - 'a' + 10
                                                   : h >= 'A' ? h - 'A' + 10
                                                              : h - '0');
            }
            i += 4;
            // A pair of surrogates (\ud83d\udc4d, as JSON writes 👍) is one code point; a lone
            // one is no character: U+FFFD.
            if (cp >= 0xd800 && cp <= 0xdbff && i + 6 < t.size() && t[i + 1] == '\\' &&
                t[i + 2] == 'u') {
              unsigned low = 0;
              bool hex = true;
              for (int k = 3; k <= 6; ++k) {
                const char h = t[i + static_cast<size_t>(k)];
                const bool digit =
                    (h >= '0' && h <= '9') || (h >= 'a' && h <= 'f') || (h >= 'A' && h <= 'F');
                hex = hex && digit;
                low = low * 16 + static_cast<unsigned>(h >= 'a'   ? h - 'a' + 10
                                                       : h >= 'A' ? h - 'A' + 10
                                                                  : h - '0');
              }
              if (hex && low >= 0xdc00 && low <= 0xdfff) {
                cp = 0x10000 + ((cp - 0xd800) << 10) + (low - 0xdc00);
                i += 6;
              }
            }
            base::utf8::append(cp >= 0xd800 && cp <= 0xdfff ? 0xfffd : cp, out);
            break;
          }
          default:
            out += e;
        }
        ++i;
      } else {
        out += t[i++];
      }
    }
    if (i >= t.size()) {
      error = "a string does not end";
      return false;
    }
    ++i;
    return true;
  };
  Rows rows;
  if (!expect('[')) return std::nullopt;
  skip();
  if (i < t.size() && t[i] == ']') return rows;
  for (;;) {
    if (!expect('[')) return std::nullopt;
    std::vector<std::string> row;
    skip();
    if (i < t.size() && t[i] == ']') {
      ++i;
    } else {
      for (;;) {
        std::string s;
        if (!string(s)) return std::nullopt;
        row.push_back(std::move(s));
        skip();
        if (i < t.size() && t[i] == ',') {
          ++i;
          continue;
        }
        if (!expect(']')) return std::nullopt;
        break;
      }
    }
    rows.push_back(std::move(row));
    skip();
    if (i < t.size() && t[i] == ',') {
      ++i;
      skip();
      if (i < t.size() && t[i] == ']') break;  // a trailing comma
      continue;
    }
    if (!expect(']')) return std::nullopt;
    return rows;
  }
  ++i;
  return rows;
}

Rows parseTextRows(std::string_view t, char kind) {
  Rows rows;
  size_t i = 0;
  while (i < t.size()) {
    size_t end = t.find('\n', i);
    if (end == std::string_view::npos) end = t.size();
    std::string_view line = t.substr(i, end - i);
    i = end + 1;
    while (!line.empty() && (line.back() == '\r' || text::isBlank(line.back())))
      line.remove_suffix(1);
    while (!line.empty() && text::isBlank(line.front()))
      line.remove_prefix(1);
    if (line.empty() || line[0] == '#') continue;
    if (kind == 's') {
      rows.push_back({std::string(line)});
    } else if (kind == 'm') {
      const size_t colon = line.find(':');
      if (colon == std::string_view::npos) continue;
      rows.push_back({std::string(line.substr(0, colon)), std::string(line.substr(colon + 1))});
    } else {
      // "from","to"
      std::vector<std::string> parts;
      size_t k = 0;
      while (k < line.size() && parts.size() < 2) {
        const size_t open = line.find('"', k);
        if (open == std::string_view::npos) break;
        const size_t close = line.find('"', open + 1);
        if (close == std::string_view::npos) break;
        parts.emplace_back(line.substr(open + 1, close - open - 1));
        k = close + 1;
      }
      if (parts.size() == 2) rows.push_back(std::move(parts));
    }
  }
  return rows;
}

}  // namespace toon::dialog
