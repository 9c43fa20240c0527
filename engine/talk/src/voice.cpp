// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/talk/voice.h"

namespace toon::talk {

base::Result<speech::Utterance> EspeakVoice::speak(std::string_view text,
                                                   const speech::ChunkSink& sink) {
  return speech::synthesize(text, options_, sink);
}

}  // namespace toon::talk
