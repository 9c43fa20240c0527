// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/lipsync/phoneme_visemes.h"

#include <algorithm>
#include <array>

namespace toon::lipsync {
namespace {

using V = fap::Viseme;
constexpr PhonemeKind S = PhonemeKind::shape;

struct Entry {
  std::string_view name;
  PhonemeViseme map;
};

constexpr PhonemeViseme one(V v, float weight = 1.0f) {
  return {S, v, V::sil, 1.0f, weight};
}
constexpr PhonemeViseme two(V a, V b, float weight = 1.0f) {
  return {S, a, b, 0.6f, weight};
}
constexpr PhonemeViseme stop(V v) {
  return {S, v, V::sil, 1.0f, 1.0f, true};
}
constexpr PhonemeViseme pause() {
  return {PhonemeKind::pause};
}
constexpr PhonemeViseme hold() {
  return {PhonemeKind::hold};
}

// Mnemonics as espeak-ng's phoneme tables spell them (phsource/phonemes and the languages'),
// sorted for binary search. The vowel choices for a cartoon face follow
// ../shared/reference/lipsync.md §2.5.
constexpr auto kTable = std::to_array<Entry>({
    {"*", one(V::RR)},                // tap ɾ (es, it)
    {"**", one(V::RR)},               // trill r (es)
    {"0", one(V::oh)},                // ɒ lot (en; en-us below)
    {"3", one(V::E, 0.6f)},           // ə letter (en; en-us below)
    {"3:", one(V::E)},                // ɜ: nurse (en; en-us below)
    {";", hold()},                    // palatalisation / linking mark
    {"@", one(V::E, 0.6f)},           // ə comma
    {"@-", hold()},                   // syllabic marker
    {"@2", one(V::E, 0.6f)},          // ə (unstressed "the", "to")
    {"@5", one(V::E, 0.6f)},          // ə (en-us "to")
    {"@L", one(V::nn)},               // syllabic l
    {"A", one(V::aa)},                // ɑ (de "Mann")
    {"A:", one(V::aa)},               // ɑː father
    {"A@", two(V::aa, V::RR)},        // ɑɹ start
    {"A~", one(V::aa)},               // ɑ̃ (fr "an")
    {"B", one(V::PP, 0.7f)},          // β (es "haba")
    {"C", one(V::kk)},                // ç (de "ich")
    {"D", one(V::TH)},                // ð then; (es "cada")
    {"E", one(V::E)},                 // ɛ dress
    {"E2", one(V::E)},                // ɛ (de unstressed)
    {"E:", one(V::E)},                // ɛː (de "Käse")
    {"E~", one(V::E)},                // ɛ̃ (fr "vin")
    {"I", one(V::ih)},                // ɪ kit
    {"I#", one(V::ih, 0.7f)},         // ᵻ roses
    {"I2", one(V::ih, 0.7f)},         // ɪ unstressed
    {"I2#", one(V::ih, 0.7f)},        // ᵻ unstressed
    {"J^", one(V::CH)},               // ʝ (es "yo")
    {"N", one(V::kk)},                // ŋ sing
    {"O", one(V::oh)},                // ɔ (de "Gott", fr "porte")
    {"O2", one(V::oh)},               // ɔ cloth (en-us)
    {"O:", one(V::oh)},               // ɔː thought
    {"O@", two(V::oh, V::RR)},        // ɔɹ north
    {"OI", two(V::oh, V::ih)},        // ɔɪ choice
    {"OY", two(V::oh, V::ih)},        // ɔʏ (de "neu")
    {"O~", one(V::oh)},               // ɔ̃ (fr "bon")
    {"Q", one(V::kk, 0.7f)},          // ɣ (es "lago")
    {"R", one(V::kk, 0.7f)},          // ʁ uvular r (de, fr): made at the back, lips relaxed
    {"R2", one(V::RR)},               // r (es)
    {"S", one(V::CH)},                // ʃ she
    {"T", one(V::TH)},                // θ thin
    {"U", one(V::ou)},                // ʊ foot
    {"U@", two(V::ou, V::RR)},        // ʊɹ cure
    {"UR", two(V::ou, V::aa, 0.8f)},  // ʊɐ (de "Uhr")
    {"V", one(V::aa, 0.8f)},          // ʌ strut
    {"W", one(V::oh, 0.8f)},          // œ (fr "neuf")
    {"W~", one(V::oh, 0.8f)},         // œ̃ (fr "un")
    {"Y", one(V::ou, 0.8f)},          // ø / ʏ (fr "peu", de "Glück")
    {"Y:", one(V::ou)},               // øː (de "schön")
    {"Z", one(V::CH)},                // ʒ vision
    {"_", pause()},                   // short pause
    {"_!", pause()},                  // pause
    {"_:", pause()},                  // pause at a comma or full stop
    {"_::", pause()},                 // long pause
    {"_|", pause()},                  // pause
    {"a", one(V::aa)},                // æ / a trap
    {"a#", one(V::aa, 0.7f)},         // ɐ (en "about")
    {"a-", one(V::aa, 0.7f)},         // reduced a (fr)
    {"aI", two(V::aa, V::ih)},        // aɪ price
    {"aI3", two(V::aa, V::ih)},       // aɪɚ fire (en-us)
    {"aI@", two(V::aa, V::ih)},       // aɪə fire
    {"aU", two(V::aa, V::ou)},        // aʊ mouth
    {"aU@", two(V::aa, V::ou)},       // aʊə hour
    {"aa", one(V::aa)},               // æ bath
    {"b", stop(V::PP)},               // b
    {"d", stop(V::DD)},               // d
    {"dZ", one(V::CH)},               // dʒ gin
    {"d[", stop(V::DD)},              // dental d (it)
    {"dz", one(V::SS)},               // dz (it "zero")
    {"e", one(V::E)},                 // e (de "See" short, fr "été")
    {"e#", one(V::E, 0.7f)},          // ɛ reduced (en "explore")
    {"e-", one(V::E, 0.6f)},          // e reduced (fr)
    {"e:", one(V::E)},                // eː (de "See")
    {"e@", one(V::E)},                // ɛə square (en; en-us below)
    {"eI", two(V::E, V::ih)},         // eɪ face
    {"f", one(V::FF)},                // f
    {"g", stop(V::kk)},               // g
    {"h", one(V::kk, 0.5f)},          // h: hardly a shape of its own
    {"i", one(V::ih)},                // i happy
    {"i:", one(V::ih)},               // iː fleece
    {"i@", two(V::ih, V::E)},         // ɪə near (en)
    {"i@3", two(V::ih, V::RR)},       // ɪɚ near (en-us)
    {"j", one(V::ih, 0.8f)},          // j yes
    {"k", stop(V::kk)},               // k
    {"l", one(V::nn)},                // l
    {"l^", one(V::nn)},               // ʎ (es "llave", it "figlio")
    {"m", one(V::PP)},                // m
    {"n", one(V::nn)},                // n
    {"n-", one(V::nn)},               // syllabic n
    {"n^", one(V::nn)},               // ɲ (es "año", fr "agneau")
    {"o", one(V::oh)},                // o
    {"o:", one(V::oh)},               // oː (de "so")
    {"o@", two(V::oh, V::RR)},        // oɹ force
    {"oI", two(V::oh, V::ih)},        // oi (es "hoy")
    {"oU", two(V::oh, V::ou)},        // oʊ / əʊ goat
    {"p", stop(V::PP)},               // p
    {"r", one(V::RR)},                // ɹ red
    {"r-", one(V::RR)},               // linking r
    {"s", one(V::SS)},                // s
    {"ss", one(V::SS)},               // long s (it)
    {"t", stop(V::DD)},               // t
    {"t#", stop(V::DD)},              // flapped t (en-us "butter")
    {"t2", stop(V::DD)},              // t (en-us), t (fr)
    {"tS", one(V::CH)},               // tʃ chin
    {"ts", one(V::SS)},               // ts (de "Zeit", it)
    {"ts2", one(V::SS)},              // ts (it)
    {"u", one(V::ou)},                // u (fr "tout", es)
    {"u:", one(V::ou)},               // uː goose
    {"v", one(V::FF)},                // v
    {"w", one(V::ou, 0.8f)},          // w west
    {"w2", one(V::ou, 0.8f)},         // w (it)
    {"x", one(V::kk)},                // x (de "Bach", es "jota")
    {"y", one(V::ou)},                // y (fr "tu", de "über")
    {"y-", one(V::ou, 0.8f)},         // ɥ (fr "lui")
    {"y:", one(V::ou)},               // yː (de "Tür")
    {"z", one(V::SS)},                // z
    {"z2", one(V::SS)},               // z (fr liaison)
});

constexpr bool sorted() {
  for (size_t i = 1; i < kTable.size(); ++i) {
    if (!(kTable[i - 1].name < kTable[i].name)) return false;
  }
  return true;
}
static_assert(sorted(), "kTable must be sorted by name for binary search");

// Where a language says a shared name differently.
struct Override {
  std::string_view language_prefix;
  std::string_view name;
  PhonemeViseme map;
};
constexpr auto kOverrides = std::to_array<Override>({
    {"en-us", "0", one(V::aa)},           // ɑ lot
    {"en-us", "3", one(V::RR, 0.6f)},     // ɚ letter
    {"en-us", "3:", one(V::RR)},          // ɝ nurse
    {"en-us", "e@", two(V::E, V::RR)},    // ɛɹ square
    {"en-us", "i@", two(V::ih, V::RR)},   // ɪɹ near
    {"en-us", "aI@", two(V::aa, V::RR)},  // aɪɚ fire
});

const PhonemeViseme* lookup(std::string_view name) {
  auto it = std::lower_bound(kTable.begin(), kTable.end(), name,
                             [](const Entry& e, std::string_view n) { return e.name < n; });
  return it != kTable.end() && it->name == name ? &it->map : nullptr;
}

// The documented fallback: the name's first letter.
PhonemeViseme guess(std::string_view name) {
  PhonemeViseme m = hold();
  m.fallback = true;
  if (name.empty()) return m;
  switch (name[0]) {
    case 'a':
    case 'A':
      return {S, V::aa, V::sil, 1.0f, 1.0f, false, true};
    case 'e':
    case 'E':
    case '@':
    case '3':
      return {S, V::E, V::sil, 1.0f, 0.8f, false, true};
    case 'i':
    case 'I':
    case 'j':
      return {S, V::ih, V::sil, 1.0f, 1.0f, false, true};
    case 'o':
    case 'O':
    case '0':
      return {S, V::oh, V::sil, 1.0f, 1.0f, false, true};
    case 'u':
    case 'U':
    case 'y':
    case 'Y':
    case 'w':
    case 'W':
      return {S, V::ou, V::sil, 1.0f, 1.0f, false, true};
    case 'p':
    case 'b':
    case 'm':
    case 'B':
      return {S, V::PP, V::sil, 1.0f, 1.0f, false, true};
    case 'f':
    case 'v':
      return {S, V::FF, V::sil, 1.0f, 1.0f, false, true};
    case 'T':
    case 'D':
      return {S, V::TH, V::sil, 1.0f, 1.0f, false, true};
    case 't':
    case 'd':
      return {S, V::DD, V::sil, 1.0f, 1.0f, false, true};
    case 'k':
    case 'g':
    case 'q':
    case 'x':
    case 'N':
    case 'h':
    case 'X':
    case 'G':
    case 'Q':
      return {S, V::kk, V::sil, 1.0f, 0.8f, false, true};
    case 'S':
    case 'Z':
    case 'c':
    case 'J':
    case 'C':
      return {S, V::CH, V::sil, 1.0f, 1.0f, false, true};
    case 's':
    case 'z':
      return {S, V::SS, V::sil, 1.0f, 1.0f, false, true};
    case 'n':
    case 'l':
    case 'L':
      return {S, V::nn, V::sil, 1.0f, 1.0f, false, true};
    case 'r':
    case 'R':
    case '*':
      return {S, V::RR, V::sil, 1.0f, 1.0f, false, true};
    case '_':
      return {PhonemeKind::pause, V::sil, V::sil, 1.0f, 1.0f, false, true};
    default:
      return m;
  }
}

}  // namespace

std::string_view stripStress(std::string_view name) {
  for (;;) {
    if (!name.empty() && (name[0] == '\'' || name[0] == ',')) {
      name.remove_prefix(1);
    } else if (name.size() >= 2 && static_cast<unsigned char>(name[0]) == 0xCB &&
               (static_cast<unsigned char>(name[1]) == 0x88 ||
                static_cast<unsigned char>(name[1]) == 0x8C)) {
      name.remove_prefix(2);  // ˈ U+02C8, ˌ U+02CC
    } else {
      return name;
    }
  }
}

PhonemeViseme phonemeViseme(std::string_view language, std::string_view name) {
  name = stripStress(name);
  // Language switches, "(en)", have no shape.
  if (name.size() >= 2 && name.front() == '(' && name.back() == ')') return hold();
  for (const Override& o : kOverrides) {
    if (language.substr(0, o.language_prefix.size()) == o.language_prefix && o.name == name)
      return o.map;
  }
  if (const PhonemeViseme* m = lookup(name)) return *m;
  return guess(name);
}

}  // namespace toon::lipsync
