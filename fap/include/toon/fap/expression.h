// FAP 2: the six MPEG-4 expressions and the expression FAP's fields.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace toon::fap {

inline constexpr int kExpressionCount = 7;  // neutral and the six

// The MPEG-4 expressions (ISO/IEC 14496-2 Annex C, table C-3).
enum class Expression : uint8_t {
  neutral = 0,   // no expression
  joy = 1,       // brows relaxed, mouth open, corners pulled back toward the ears
  sadness = 2,   // inner brows bent up, eyes slightly closed, mouth relaxed
  anger = 3,     // inner brows pulled down and together, eyes wide, lips pressed or teeth shown
  fear = 4,      // brows raised and pulled together, inner brows bent up, eyes tense and alert
  disgust = 5,   // brows and lids relaxed, upper lip raised and curled
  surprise = 6,  // brows raised, upper lids wide open, lower lids relaxed, jaw open
};

// One row of the expression table.
struct ExpressionInfo {
  Expression expression;
  std::string_view name;         // "joy", …
  std::string_view description;  // the look
};

// Rows for expressions 0..6 in order.
std::span<const ExpressionInfo, kExpressionCount> expressionTable();

// The row of an expression.
const ExpressionInfo& expressionInfo(Expression expression);

// The expression 0..6, or nullopt.
std::optional<Expression> expressionByNumber(int number);

// The expression with this name ("joy"; matched without regard to case), or nullopt.
std::optional<Expression> expressionByName(std::string_view name);

// FAP 2's fields, in file order. The face shows select1 × intensity1/63 + select2 × intensity2/63.
struct ExpressionFap {
  uint8_t select1 = 0;     // first expression 0..6
  uint8_t intensity1 = 0;  // its intensity 0..63
  uint8_t select2 = 0;     // second expression 0..6
  uint8_t intensity2 = 0;  // its intensity 0..63
  bool init_face = false;  // init_face bit
  bool def = false;        // expression_def bit
  friend constexpr bool operator==(const ExpressionFap&, const ExpressionFap&) = default;
};

inline constexpr int kIntensityMax = 63;

// Packs FAP 2 into one integer for a 68-value expression line:
// select1 + 10 × intensity1 + 1000 × select2 + 10000 × intensity2 + 1000000 × init_face
// + 10000000 × def. So 631 is joy at full intensity (see docs/formats.md).
int32_t packExpression(const ExpressionFap& e);

// The inverse of packExpression, or nullopt where a field is out of range.
std::optional<ExpressionFap> unpackExpression(int64_t packed);

}  // namespace toon::fap
