// Text helpers of the AIML interpreter (private): UTF-8 case, words, trimming.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace toon::dialog::text {

// Upper- and lower-case of UTF-8 text: ASCII, Latin-1, Latin Extended-A, Greek and Cyrillic
// letters; other code points and invalid bytes are kept as they are.
std::string upper(std::string_view s);
std::string lower(std::string_view s);

// The words of a text, split at ASCII blanks.
std::vector<std::string> words(std::string_view s);

// Words joined by single spaces.
std::string join(const std::vector<std::string>& words, size_t first = 0,
                 size_t count = std::string::npos);

// Blanks collapsed to single spaces, none at either end.
std::string collapse(std::string_view s);

// The first letter upper-cased (sentence), or every word's (formal).
std::string sentenceCase(std::string_view s);
std::string formalCase(std::string_view s);

// Whether a byte is an ASCII blank.
inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// The length of a Unicode space (U+00A0 no-break space, U+2000–U+200A, U+3000, …; `blank`
// true) or of an invisible joiner (U+200B, U+200D, U+2060, U+FEFF; `blank` false) at s[i], else 0.
size_t unicodeSpace(std::string_view s, size_t i, bool& blank);

// Invalid UTF-8 replaced by '?', control characters by spaces: what the bot may safely read.
std::string sanitised(std::string_view s);

// Typographic punctuation as the ASCII people type for it, so that one pattern catches both:
// ’ ‘ ‛ ′ ʼ → ', “ ” „ ‟ ″ « » ‹ › → ", … → "...", – — ― ‒ − → " - ", ‐ ‑ → -, and the Spanish
// ¿ ¡ (which open a sentence) → a space. Everything else is kept byte for byte.
std::string asciiPunctuation(std::string_view s);

}  // namespace toon::dialog::text
