// A voice speaks a text: PCM and the phonemes at the samples where they fall, handed out chunk by
// chunk while it is made. espeak-ng is the first; a voice whose audio toonface did not make (a
// recording, another TTS) gives the same with phonemes found in its audio.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>

#include "toon/base/result.h"
#include "toon/speech/synthesizer.h"

namespace toon::talk {

class Voice {
 public:
  virtual ~Voice() = default;
  // Speaks `text` (UTF-8): the whole utterance (mono PCM at its sample rate, phonemes in
  // increasing sample order, its language), also handed to `sink` chunk by chunk as it is made;
  // `sink` returning false stops it. Fails where the voice cannot speak at all.
  virtual base::Result<speech::Utterance> speak(std::string_view text,
                                                const speech::ChunkSink& sink) = 0;
  // The language it speaks, for the phoneme tables before an utterance names its own ("en-us").
  virtual std::string language() const = 0;
  // The rate of its PCM (Hz), known before it speaks (a stream's chunks are timed by it).
  virtual int sampleRate() const = 0;
};

// espeak-ng with these options (the process has one espeak-ng: calls from many threads take turns,
// one utterance at a time).
class EspeakVoice final : public Voice {
 public:
  explicit EspeakVoice(speech::VoiceOptions options) : options_(std::move(options)) {}
  base::Result<speech::Utterance> speak(std::string_view text,
                                        const speech::ChunkSink& sink) override;
  std::string language() const override { return options_.voice; }
  int sampleRate() const override { return speech::kSampleRate; }
  const speech::VoiceOptions& options() const { return options_; }

 private:
  speech::VoiceOptions options_;
};

}  // namespace toon::talk
