// SPDX-License-Identifier: GPL-3.0-or-later
#include "text.h"

#include <cstdint>

#include "toon/base/utf8.h"

namespace toon::dialog::text {
namespace {

uint32_t toUpper(uint32_t c) {
  if (c >= 'a' && c <= 'z') return c - 32;
  if ((c >= 0xe0 && c <= 0xfe && c != 0xf7)) return c - 32;  // Latin-1
  if (c >= 0x100 && c <= 0x17f && c != 0x130 && c != 0x131 && c != 0x138 && c != 0x149 &&
      c != 0x17f) {
    const bool odd_upper = (c >= 0x139 && c <= 0x148) || (c >= 0x179 && c <= 0x17e);
    return odd_upper ? ((c & 1) ? c : c - 1) : ((c & 1) ? c - 1 : c);  // Latin Extended-A pairs
  }
  if (c >= 0x3b1 && c <= 0x3c9 && c != 0x3c2) return c - 32;  // Greek
  if (c >= 0x430 && c <= 0x44f) return c - 32;                // Cyrillic
  if (c >= 0x450 && c <= 0x45f) return c - 80;
  return c;
}

uint32_t toLower(uint32_t c) {
  if (c >= 'A' && c <= 'Z') return c + 32;
  if (c >= 0xc0 && c <= 0xde && c != 0xd7) return c + 32;
  if (c >= 0x100 && c <= 0x17f && c != 0x130 && c != 0x131 && c != 0x138 && c != 0x149 &&
      c != 0x17f) {
    const bool odd_upper = (c >= 0x139 && c <= 0x148) || (c >= 0x179 && c <= 0x17e);
    return odd_upper ? ((c & 1) ? c + 1 : c) : ((c & 1) ? c : c + 1);
  }
  if (c >= 0x391 && c <= 0x3a9 && c != 0x3a2) return c + 32;
  if (c >= 0x410 && c <= 0x42f) return c + 32;
  if (c >= 0x400 && c <= 0x40f) return c + 80;
  return c;
}

template <class F>
std::string mapped(std::string_view s, F f) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 0x80) {
      out += static_cast<char>(f(b));
      ++i;
      continue;
    }
    uint32_t cp = 0;
    const size_t len = base::utf8::decode(s, i, cp);
    if (len == 0) {
      out += s[i++];
      continue;
    }
    base::utf8::append(f(cp), out);
    i += len;
  }
  return out;
}

}  // namespace

std::string upper(std::string_view s) {
  return mapped(s, toUpper);
}
std::string lower(std::string_view s) {
  return mapped(s, toLower);
}

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && isBlank(s[i]))
      ++i;
    const size_t start = i;
    while (i < s.size() && !isBlank(s[i]))
      ++i;
    if (i > start) out.emplace_back(s.substr(start, i - start));
  }
  return out;
}

std::string join(const std::vector<std::string>& w, size_t first, size_t count) {
  std::string out;
  const size_t end = count == std::string::npos ? w.size() : std::min(w.size(), first + count);
  for (size_t i = first; i < end; ++i) {
    if (i > first) out += ' ';
    out += w[i];
  }
  return out;
}

std::string collapse(std::string_view s) {
  return join(words(s));
}

std::string sentenceCase(std::string_view s) {
  std::string out(s);
  for (size_t i = 0; i < out.size(); ++i) {
    if (!isBlank(out[i])) {
      uint32_t cp = 0;
      const size_t len = base::utf8::decode(out, i, cp);
      if (len == 0) break;
      std::string up;
      base::utf8::append(toUpper(cp), up);
      out.replace(i, len, up);
      break;
    }
  }
  return out;
}

std::string formalCase(std::string_view s) {
  std::string out;
  bool start = true;
  for (size_t i = 0; i < s.size();) {
    if (isBlank(s[i])) {
      out += s[i++];
      start = true;
      continue;
    }
    uint32_t cp = 0;
    const size_t len = base::utf8::decode(s, i, cp);
    if (len == 0) {
      out += s[i++];
      start = false;
      continue;
    }
    base::utf8::append(start ? toUpper(cp) : toLower(cp), out);
    start = false;
    i += len;
  }
  return out;
}

size_t unicodeSpace(std::string_view s, size_t i, bool& blank) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  if (b0 != 0xc2 && b0 != 0xe1 && b0 != 0xe2 && b0 != 0xe3 && b0 != 0xef) return 0;
  uint32_t cp = 0;
  const size_t len = base::utf8::decode(s, i, cp);
  if (len == 0) return 0;
  blank = true;
  if (cp == 0xa0 || cp == 0x1680 || (cp >= 0x2000 && cp <= 0x200a) || cp == 0x2028 ||
      cp == 0x2029 || cp == 0x202f || cp == 0x205f || cp == 0x3000) {
    return len;
  }
  blank = false;
  // Joiners, the byte-order mark and the emoji variation selectors (U+FE0E, U+FE0F: "❤️" is
  // U+2764 U+FE0F) change no word.
  if (cp == 0x200b || cp == 0x200c || cp == 0x200d || cp == 0x2060 || cp == 0xfeff ||
      cp == 0xfe0e || cp == 0xfe0f)
    return len;
  return 0;
}

std::string sanitised(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 0x80) {
      out += (b < 0x20 || b == 0x7f) ? ' ' : static_cast<char>(b);
      ++i;
      continue;
    }
    uint32_t cp = 0;
    const size_t len = base::utf8::decode(s, i, cp);
    if (len == 0) {
      out += '?';
      ++i;
    } else {
      out.append(s.substr(i, len));
      i += len;
    }
  }
  return out;
}

std::string asciiPunctuation(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b != 0xc2 && b != 0xca && b != 0xe2) {  // the lead bytes of the characters below
      out += s[i++];
      continue;
    }
    uint32_t cp = 0;
    const size_t len = base::utf8::decode(s, i, cp);
    if (len == 0) {
      out += s[i++];
      continue;
    }
    i += len;
    switch (cp) {
      case 0x2018:  // ‘
      case 0x2019:  // ’
      case 0x201b:  // ‛
      case 0x2032:  // ′
      case 0x02bc:  // ʼ
        out += '\'';
        break;
      case 0x201c:  // “
      case 0x201d:  // ”
      case 0x201e:  // „
      case 0x201f:  // ‟
      case 0x2033:  // ″
      case 0x00ab:  // «
      case 0x00bb:  // »
      case 0x2039:  // ‹
      case 0x203a:  // ›
        out += '"';
        break;
      case 0x2026:  // …
        out += "...";
        break;
      case 0x2012:  // ‒
      case 0x2013:  // –
      case 0x2014:  // —
      case 0x2015:  // ―
      case 0x2212:  // −
        out += " - ";
        break;
      case 0x2010:  // ‐
      case 0x2011:  // ‑
        out += '-';
        break;
      case 0x00bf:  // ¿
      case 0x00a1:  // ¡
        out += ' ';
        break;
      default:
        out.append(s.substr(i - len, len));
    }
  }
  return out;
}

}  // namespace toon::dialog::text
