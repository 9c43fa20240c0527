// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/viseme.h"

#include <array>
#include <cassert>

#include "ascii.h"

namespace toon::fap {
namespace {

constexpr std::array<VisemeInfo, kVisemeCount> kTable = {{
    {Viseme::sil, "sil", "", "(silence)"},
    {Viseme::PP, "PP", "p, b, m", "put, bed, mill"},
    {Viseme::FF, "FF", "f, v", "far, voice"},
    {Viseme::TH, "TH", "T, D", "think, that"},
    {Viseme::DD, "DD", "t, d", "tip, doll"},
    {Viseme::kk, "kk", "k, g", "call, gas"},
    {Viseme::CH, "CH", "tS, dZ, S", "chair, join, she"},
    {Viseme::SS, "SS", "s, z", "sir, zeal"},
    {Viseme::nn, "nn", "n, l", "lot, not"},
    {Viseme::RR, "RR", "r", "red"},
    {Viseme::aa, "aa", "A:", "car"},
    {Viseme::E, "E", "e", "bed"},
    {Viseme::ih, "ih", "I", "tip"},
    {Viseme::oh, "oh", "Q", "top"},
    {Viseme::ou, "ou", "U", "book"},
}};

}  // namespace

std::span<const VisemeInfo, kVisemeCount> visemeTable() {
  return kTable;
}

const VisemeInfo& visemeInfo(Viseme viseme) {
  const auto i = static_cast<size_t>(viseme);
  assert(i < kTable.size() && "visemeInfo: not a viseme");
  return kTable[i];
}

std::optional<Viseme> visemeByNumber(int number) {
  if (number < 0 || number >= kVisemeCount) return std::nullopt;
  return static_cast<Viseme>(number);
}

std::optional<Viseme> visemeByName(std::string_view name) {
  for (const VisemeInfo& row : kTable) {
    if (equalsIgnoringCase(row.name, name)) return row.viseme;
  }
  return std::nullopt;
}

int32_t packViseme(const VisemeFap& v) {
  assert(v.select1 < kVisemeCount && v.select2 < kVisemeCount && v.blend <= kBlendMax &&
         "packViseme: field out of range");
  return v.select1 + 100 * v.select2 + 10000 * (kBlendMax - v.blend) + (v.def ? 1000000 : 0);
}

std::optional<VisemeFap> unpackViseme(int64_t packed) {
  if (packed < 0 || packed > 1999999) return std::nullopt;
  const auto select1 = packed % 100;
  const auto select2 = (packed / 100) % 100;
  const auto weight2 = (packed / 10000) % 100;
  const auto def = packed / 1000000;
  if (select1 >= kVisemeCount || select2 >= kVisemeCount || weight2 > kBlendMax) {
    return std::nullopt;
  }
  return VisemeFap{static_cast<uint8_t>(select1), static_cast<uint8_t>(select2),
                   static_cast<uint8_t>(kBlendMax - weight2), def == 1};
}

}  // namespace toon::fap
