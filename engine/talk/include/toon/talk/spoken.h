// Speech for the face: a voice's utterance and the viseme track its phonemes make, and the
// arithmetic of putting pieces of speech one after another on a timeline.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string_view>
#include <vector>

#include "toon/base/result.h"
#include "toon/fap/viseme_track.h"
#include "toon/lipsync/coarticulation.h"
#include "toon/speech/synthesizer.h"
#include "toon/talk/voice.h"

namespace toon::talk {

struct Spoken {
  speech::Utterance utterance;
  fap::VisemeTrack track;  // seconds from the utterance's first sample
};

// `text` spoken by `voice` with its viseme track (phoneme samples / sample rate = times); `sink`
// gets the audio as it is made.
base::Result<Spoken> speak(Voice& voice, std::string_view text,
                           const lipsync::CoarticulationOptions& coarticulation = {},
                           const speech::ChunkSink& sink = {});

// The timed phonemes of an utterance, seconds from its start.
std::vector<lipsync::TimedPhoneme> timedPhonemes(const speech::Utterance& utterance);

// The track moved `seconds` later.
fap::VisemeTrack shifted(fap::VisemeTrack track, double seconds);

// `piece` moved `seconds` later and appended to `track` (a reply spoken sentence by sentence);
// its keys at or before the track's last key are left out, so the keys stay in time order.
void appendShifted(fap::VisemeTrack& track, const fap::VisemeTrack& piece, double seconds);

// `piece` played after what `whole` holds: its samples, phonemes and track keys moved on by the
// samples `whole` has; `whole` takes the first notice either has.
void appendSpoken(Spoken& whole, Spoken piece);

}  // namespace toon::talk
