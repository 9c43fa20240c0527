// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/talk/input.h"

#include "toon/base/utf8.h"

namespace toon::talk {

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      out += ' ';
    } else if (c == 0xC2 && i + 1 < text.size() &&
               static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9F) {
      out += ' ';  // a C1 control (U+0080..U+009F), CSI among them
      ++i;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string sanitizeInput(std::string_view line, std::string& notice, size_t max_bytes) {
  std::string out;
  bool replaced = false, cut = false;
  for (size_t i = 0; i < line.size();) {
    const size_t n = base::utf8::length(line, i);
    const bool control = n == 1 && (static_cast<unsigned char>(line[i]) < 0x20 || line[i] == 0x7f);
    if (n == 0 || control) {
      if (!(control && (line[i] == '\t' || line[i] == '\r' || line[i] == '\n'))) replaced = true;
      if (!out.empty() && out.back() != ' ') out += ' ';
      i += n == 0 ? 1 : n;
      continue;
    }
    if (line[i] == ' ' && (out.empty() || out.back() == ' ')) {
      ++i;
      continue;
    }
    if (out.size() + n > max_bytes) {
      cut = true;
      break;
    }
    out.append(line.substr(i, n));
    i += n;
  }
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  notice.clear();
  if (replaced) notice = "characters that are not text were left out";
  if (cut) {
    notice += (notice.empty() ? "" : "; ");
    notice += "the line was cut to its first " + std::to_string(max_bytes) + " bytes";
  }
  return out;
}

}  // namespace toon::talk
