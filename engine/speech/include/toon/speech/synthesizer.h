// The voice: espeak-ng, owned here alone. Its state is global to the process, so every call goes
// through one lock; synthesis runs on the caller's thread (espeak's synchronous mode) and hands
// out the PCM with the phoneme events at the sample where each falls.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "toon/base/result.h"

namespace toon::speech {

// The rate espeak-ng writes its PCM at (Hz, mono, 16-bit): fixed by espeak-ng, and checked when it
// starts, so that code that streams its chunks (serve) can time them before an Utterance exists.
constexpr int kSampleRate = 22050;

struct Voice {
  std::string name;      // "English_(America)"
  std::string language;  // "en-us": what --voice takes
  std::string file;      // "gmw/en-US"
};

struct VoiceOptions {
  std::string voice = "en-us";  // a language or voice name (toonface voices lists them)
  int rate = 175;               // words per minute, 80..450
  int pitch = 50;               // 0..100
  int volume = 100;             // 0..200
};

struct PhonemeEvent {
  std::string name;    // espeak-ng mnemonic ("aI", "_:")
  int64_t sample = 0;  // where it falls in the utterance's PCM
};

struct Utterance {
  int sample_rate = kSampleRate;
  std::vector<int16_t> pcm;            // mono
  std::vector<PhonemeEvent> phonemes;  // in increasing sample order, each inside pcm
  std::string language;                // the voice's language, for the phoneme tables
  std::string notice;                  // a fallback taken ("voice 'xx' not found: …"), or empty
  double seconds() const { return static_cast<double>(pcm.size()) / sample_rate; }
};

// Called as synthesis goes with each new piece of audio and the phonemes that fall in it (their
// samples count from the start of the utterance). Returning false stops the synthesis.
using ChunkSink =
    std::function<bool(std::span<const int16_t> pcm, std::span<const PhonemeEvent> phonemes)>;

// The installed voices, by language.
base::Result<std::vector<Voice>> voices();

// Speaks `text` (UTF-8): the whole utterance, also handed out chunk by chunk to `sink` while it is
// made. A voice that is not installed falls back to its language's base voice, then to "en",
// saying so in notice. Fails where espeak-ng's data is missing.
base::Result<Utterance> synthesize(std::string_view text, const VoiceOptions& options,
                                   const ChunkSink& sink = {});

}  // namespace toon::speech
