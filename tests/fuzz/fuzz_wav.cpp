// libFuzzer target for the WAV reader: never crash; what parses writes back and parses the same.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "toon/audio/wav.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto pcm = toon::audio::parseWav(bytes, "fuzz.wav");
  if (!pcm) {
    if (pcm.error().file != "fuzz.wav" || pcm.error().message.empty()) std::abort();
    return 0;
  }
  if (pcm.value().samples.size() > size) std::abort();
  auto again = toon::audio::parseWav(toon::audio::wavBytes(pcm.value()), "again.wav");
  if (!again || again.value().samples != pcm.value().samples ||
      again.value().sample_rate != pcm.value().sample_rate ||
      again.value().channels != pcm.value().channels)
    std::abort();
  return 0;
}
