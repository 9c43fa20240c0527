// Timed phonemes → a viseme track the speech layer plays: each phoneme's visemes hold between
// smooth transitions centred on its boundaries (anticipation: the next shape starts before its
// sound), the lips close before the release of p and b, short pauses relax the mouth, long ones
// rest it. docs/speech.md draws it.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "toon/anim/layers.h"

namespace toon::expr {

struct TimedPhoneme {
  std::string name;  // espeak-ng mnemonic
  double time = 0;   // seconds from the start of the audio (espeak's event: a stop's release)
};

struct CoarticulationOptions {
  double anticipation = 0.035;  // s: half the width of a transition, centred on the boundary
  double closure = 0.045;       // s: a stop's closure begins this much before its event (at most
                                // half the phoneme before it)
  double short_pause = 0.14;    // s: pauses shorter than this relax the mouth; longer ones rest it
  float relaxed = 0.35f;        // how much of the shape before a short pause stays in it
};

// The viseme track of timed phonemes (in increasing time) ending at `end` seconds, in `language`.
// Weights of each key sum to 1 (sil takes what the shapes leave). Empty for no phonemes.
anim::VisemeTrack visemeTrack(std::span<const TimedPhoneme> phonemes, double end,
                              std::string_view language, const CoarticulationOptions& options = {});

}  // namespace toon::expr
