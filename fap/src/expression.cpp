// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/expression.h"

#include <array>
#include <cassert>

#include "ascii.h"

namespace toon::fap {
namespace {

constexpr std::array<ExpressionInfo, kExpressionCount> kTable = {{
    {Expression::neutral, "neutral", "no expression"},
    {Expression::joy, "joy", "brows relaxed, mouth open, corners pulled back toward the ears"},
    {Expression::sadness, "sadness", "inner brows bent up, eyes slightly closed, mouth relaxed"},
    {Expression::anger, "anger",
     "inner brows pulled down and together, eyes wide, lips pressed or open showing teeth"},
    {Expression::fear, "fear",
     "brows raised and pulled together, inner brows bent up, eyes tense and alert"},
    {Expression::disgust, "disgust", "brows and lids relaxed, upper lip raised and curled"},
    {Expression::surprise, "surprise",
     "brows raised, upper lids wide open, lower lids relaxed, jaw open"},
}};

}  // namespace

std::span<const ExpressionInfo, kExpressionCount> expressionTable() {
  return kTable;
}

const ExpressionInfo& expressionInfo(Expression expression) {
  const auto i = static_cast<size_t>(expression);
  assert(i < kTable.size() && "expressionInfo: not an expression");
  return kTable[i];
}

std::optional<Expression> expressionByNumber(int number) {
  if (number < 0 || number >= kExpressionCount) return std::nullopt;
  return static_cast<Expression>(number);
}

std::optional<Expression> expressionByName(std::string_view name) {
  for (const ExpressionInfo& row : kTable) {
    if (equalsIgnoringCase(row.name, name)) return row.expression;
  }
  return std::nullopt;
}

int32_t packExpression(const ExpressionFap& e) {
  assert(e.select1 < kExpressionCount && e.select2 < kExpressionCount &&
         e.intensity1 <= kIntensityMax && e.intensity2 <= kIntensityMax &&
         "packExpression: field out of range");
  return e.select1 + 10 * e.intensity1 + 1000 * e.select2 + 10000 * e.intensity2 +
         (e.init_face ? 1000000 : 0) + (e.def ? 10000000 : 0);
}

std::optional<ExpressionFap> unpackExpression(int64_t packed) {
  if (packed < 0 || packed > 11999999) return std::nullopt;
  const auto select1 = packed % 10;
  const auto intensity1 = (packed / 10) % 100;
  const auto select2 = (packed / 1000) % 10;
  const auto intensity2 = (packed / 10000) % 100;
  const auto init_face = (packed / 1000000) % 10;
  const auto def = packed / 10000000;
  if (select1 >= kExpressionCount || select2 >= kExpressionCount || intensity1 > kIntensityMax ||
      intensity2 > kIntensityMax || init_face > 1) {
    return std::nullopt;
  }
  return ExpressionFap{static_cast<uint8_t>(select1),
                       static_cast<uint8_t>(intensity1),
                       static_cast<uint8_t>(select2),
                       static_cast<uint8_t>(intensity2),
                       init_face == 1,
                       def == 1};
}

}  // namespace toon::fap
