// espeak-ng's phoneme names → MPEG-4 visemes. One table for the mnemonics espeak-ng's languages
// share, a few entries per language where one name sounds different (en's "0" is rounded, en-us's
// is not), diphthongs split into two visemes, stress marks stripped. docs/speech.md lists it.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string_view>

#include "toon/fap/viseme.h"

namespace toon::lipsync {

enum class PhonemeKind : uint8_t {
  shape,  // a mouth shape: first (and second) viseme
  pause,  // a pause (_ _: _! …): the mouth relaxes toward rest
  hold,   // no shape of its own (; @- language switches): the previous shape goes on
};

struct PhonemeViseme {
  PhonemeKind kind = PhonemeKind::hold;
  fap::Viseme first = fap::Viseme::sil;
  fap::Viseme second = fap::Viseme::sil;  // a diphthong's end; sil where there is none
  float split = 1.0f;                     // share of the phoneme's time on first (0.6 for two)
  float weight = 1.0f;                    // how far the shape is reached (reduced vowels: less)
  bool stop = false;                      // p b (t d k g): espeak times it at the release, so the
                                          // closure comes before the event
  bool fallback = false;                  // not in the table: guessed from the name's letters
};

// The name without espeak-ng 1.52's stress prefixes (' , ˈ ˌ).
std::string_view stripStress(std::string_view name);

// The visemes of espeak-ng phoneme `name` (mnemonic, not IPA) spoken in `language` ("en-us",
// "de", …: the voice's language). Names outside the table go through the documented fallback
// (first letter: vowels to their nearest vowel viseme, consonants by place) with fallback = true.
PhonemeViseme phonemeViseme(std::string_view language, std::string_view name);

}  // namespace toon::lipsync
