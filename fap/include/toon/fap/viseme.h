// FAP 1: the 15 MPEG-4 visemes and the viseme FAP's fields.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace toon::fap {

inline constexpr int kVisemeCount = 15;

// The MPEG-4 visemes (ISO/IEC 14496-2 Annex C, table C-4); phonemes in SAMPA.
enum class Viseme : uint8_t {
  sil = 0,  // silence: the neutral, closed mouth
  PP = 1,   // p, b, m: lips pressed together (put, bed, mill)
  FF = 2,   // f, v: lower lip against the upper teeth (far, voice)
  TH = 3,   // T, D: tongue tip between the teeth (think, that)
  DD = 4,   // t, d: tongue tip on the ridge behind the upper teeth (tip, doll)
  kk = 5,   // k, g: back of the tongue raised (call, gas)
  CH = 6,   // tS, dZ, S: lips rounded forward, teeth close (chair, join, she)
  SS = 7,   // s, z: teeth close, lips spread (sir, zeal)
  nn = 8,   // n, l: tongue tip up, mouth slightly open (lot, not)
  RR = 9,   // r: lips slightly rounded (red)
  aa = 10,  // A: : jaw wide open (car)
  E = 11,   // e: mouth half open, lips spread (bed)
  ih = 12,  // I: mouth slightly open, lips spread (tip)
  oh = 13,  // Q: lips rounded, jaw open (top)
  ou = 14,  // U: lips rounded and pushed forward (book)
};

// One row of the viseme table.
struct VisemeInfo {
  Viseme viseme;
  std::string_view name;      // "sil", "PP", …
  std::string_view phonemes;  // SAMPA phonemes, comma separated ("p, b, m")
  std::string_view examples;  // English example words
};

// Rows for visemes 0..14 in order.
std::span<const VisemeInfo, kVisemeCount> visemeTable();

// The row of a viseme.
const VisemeInfo& visemeInfo(Viseme viseme);

// The viseme 0..14, or nullopt.
std::optional<Viseme> visemeByNumber(int number);

// The viseme with this name ("aa"; matched without regard to case), or nullopt.
std::optional<Viseme> visemeByName(std::string_view name);

// FAP 1's fields. The mouth shown is select1 × blend/63 + select2 × (1 − blend/63): blend 63 shows
// select1 alone, blend 0 select2 alone.
struct VisemeFap {
  uint8_t select1 = 0;  // first viseme 0..14
  uint8_t select2 = 0;  // second viseme 0..14
  uint8_t blend = 63;   // weight of select1 in 63rds, 0..63
  bool def = false;     // viseme_def: the frame's low-level FAPs define this viseme
  friend constexpr bool operator==(const VisemeFap&, const VisemeFap&) = default;
};

inline constexpr int kBlendMax = 63;

// Packs FAP 1 into one integer for a 68-value expression line:
// select1 + 100 × select2 + 10000 × (63 − blend) + 1000000 × def.
// So 0 is silence, 10 the pure viseme aa, and 320110 aa with 32/63 of PP (see docs/formats.md).
int32_t packViseme(const VisemeFap& v);

// The inverse of packViseme, or nullopt where a field is out of range.
std::optional<VisemeFap> unpackViseme(int64_t packed);

}  // namespace toon::fap
