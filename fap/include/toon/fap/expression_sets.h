// Viseme and emotion FAP sets: the mouth shape of each MPEG-4 viseme and the face of each MPEG-4
// expression, as 68-value lines (visemes.expr, emotions.expr in one folder), found by label.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <string>

#include "toon/base/result.h"
#include "toon/fap/expression.h"
#include "toon/fap/frame.h"
#include "toon/fap/viseme.h"

namespace toon::fap {

struct ExpressionSets {
  std::array<Frame, fap::kVisemeCount> visemes;       // index = viseme 0 (sil) .. 14 (ou)
  std::array<Frame, fap::kExpressionCount> emotions;  // index = expression 0 .. 6
};

// Reads FOLDER/visemes.expr (lines labelled sil, PP, …, ou) and FOLDER/emotions.expr (neutral,
// joy, …, surprise). Labels match exactly (as the tables spell them); a missing one is an error
// naming the file and the label.
base::Result<ExpressionSets> readExpressionSets(const std::string& folder);

}  // namespace toon::fap
