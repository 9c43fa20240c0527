// Timed phonemes → a viseme track the speech layer plays: each phoneme's visemes hold between
// smooth transitions centred on its boundaries (anticipation: the next shape starts before its
// sound), the lips close before the release of p and b, short pauses relax the mouth, long ones
// rest it. docs/speech.md draws it.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "toon/fap/viseme_track.h"

namespace toon::lipsync {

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

// The stages, each a pure function over a timeline of segments (Rhubarb's animate() chains its
// stages the same way); visemeTrack() runs them in order, and each is tested alone.

using Weights = std::array<float, fap::kVisemeCount>;  // per viseme; sums to 1 (sil included)

// A stretch of the timeline with one target shape.
struct Segment {
  double start = 0, end = 0;  // seconds
  Weights weight{};           // the shape held
  bool pause = false;         // a pause (or a hold at the very start): the mouth rests
  bool stop = false;          // p b t d k g: timed by espeak at the release
};
using Timeline = std::vector<Segment>;

// 1. Segments from one phoneme event to the next (the last ends at `end`): holds extend the
// segment before them, a diphthong splits at its split into two shapes, pauses rest.
Timeline phonemeSegments(std::span<const TimedPhoneme> phonemes, double end,
                         std::string_view language);

// 2. Each stop's closure moved before its event: the stop starts min(closure, half the segment
// before) earlier, taken from the segment before.
Timeline closuresBeforeStops(Timeline timeline, const CoarticulationOptions& options);

// The pause rule: the shape a pause of `duration` seconds holds after `previous` (null where the
// pause starts the timeline or follows another pause). Short pauses after a shape keep
// `relaxed` of it; others rest.
Weights pauseWeights(const Segment* previous, double duration,
                     const CoarticulationOptions& options);

// 3. pauseWeights applied to every pause.
Timeline relaxedPauses(Timeline timeline, const CoarticulationOptions& options);

// 4. Keys: each segment holds its weights between transitions centred on its boundaries (half
// as wide as the anticipation each side, never more than 45 % of either segment), rest before the
// first and after the last.
fap::VisemeTrack transitions(const Timeline& timeline, const CoarticulationOptions& options);

// The viseme track of timed phonemes (in increasing time) ending at `end` seconds, in `language`:
// the four stages in order. Weights of each key sum to 1 (sil takes what the shapes leave). Empty
// for no phonemes.
fap::VisemeTrack visemeTrack(std::span<const TimedPhoneme> phonemes, double end,
                             std::string_view language, const CoarticulationOptions& options = {});

}  // namespace toon::lipsync
