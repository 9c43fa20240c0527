// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/expression_sets.h"

#include <string_view>

#include "toon/fap/expression_lines.h"

namespace toon::fap {
namespace {

// Fills out[i] with the line labelled name(i), for i in 0..N-1.
template <size_t N, typename NameOf>
base::Status fill(const std::string& path, std::array<Frame, N>& out, NameOf name_of) {
  auto lines = readExpressionLines(path);
  if (!lines) return lines.error();
  for (size_t i = 0; i < N; ++i) {
    const std::string_view name = name_of(i);
    const ExpressionLine* line = findExpression(lines.value(), name);
    if (line == nullptr || line->label.empty()) {
      return base::Error{path, 0, 0, "no line labelled '" + std::string(name) + "'"};
    }
    out[i] = line->frame;
  }
  return base::Ok{};
}

}  // namespace

base::Result<ExpressionSets> readExpressionSets(const std::string& folder) {
  ExpressionSets sets;
  if (base::Status s = fill(folder + "/visemes.expr", sets.visemes,
                            [](size_t i) { return fap::visemeTable()[i].name; });
      !s) {
    return s.error();
  }
  if (base::Status s = fill(folder + "/emotions.expr", sets.emotions,
                            [](size_t i) { return fap::expressionTable()[i].name; });
      !s) {
    return s.error();
  }
  return sets;
}

}  // namespace toon::fap
