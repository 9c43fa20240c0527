// Speech for the face: text → espeak-ng audio and phonemes → a viseme track, and the animator that
// speaks it with a mood.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "toon/anim/animator.h"
#include "toon/anim/clock.h"
#include "toon/app/scene.h"
#include "toon/audio/output.h"
#include "toon/audio/wav.h"
#include "toon/lipsync/coarticulation.h"
#include "toon/speech/synthesizer.h"

namespace toon::app {

struct Spoken {
  speech::Utterance utterance;
  fap::VisemeTrack track;  // seconds from the utterance's first sample
};

// Synthesizes `text` and makes its viseme track (phoneme samples / sample rate = times).
fap::Result<Spoken> speak(std::string_view text, const speech::VoiceOptions& voice,
                          const lipsync::CoarticulationOptions& coarticulation = {},
                          const speech::ChunkSink& sink = {});

// The timed phonemes of an utterance, seconds from its start.
std::vector<lipsync::TimedPhoneme> timedPhonemes(const speech::Utterance& utterance);

// The track moved `seconds` later.
fap::VisemeTrack shifted(fap::VisemeTrack track, double seconds);

// `piece` moved `seconds` later and appended to `track` (a reply spoken sentence by sentence);
// its keys at or before the track's last are left out, so the keys stay in increasing time.
void appendShifted(fap::VisemeTrack& track, const fap::VisemeTrack& piece, double seconds);

// The utterance as a WAV's PCM.
audio::Pcm pcm(const speech::Utterance& utterance);

// The clock of a sound output: the frames it consumed less its latency, in seconds. The output
// must outlive the clock.
anim::AudioClock audioClock(const audio::Output& output);

// The mood intensity say, play and chat use unless told: the emotion sets a fifth beyond what
// they are made at, a cartoon's overstatement (docs/expressions.md).
constexpr float kDefaultMoodIntensity = 1.2f;

// An animator for a scene: its viseme sets × `articulation` (anim::articulated: 0.6 subtle, 1 the
// sets as made, up to 1.5 broader), idle on, no speech yet.
anim::Animator animatorFor(const Scene& scene, float articulation = 1.0f);

// Shows `mood` (joy … surprise; neutral or nullopt: none) at `intensity` (0..1.5, × the emotion
// set) from `start` to `end`.
void setMood(anim::Animator& animator, const Scene& scene, std::optional<fap::Expression> mood,
             float intensity, double start, double end);

// Says `spoken` aloud in a window on the scene, live: the sound through the audio device (the
// null sink where there is none, or with `null_audio`; `notice` gets the line saying which before
// the window opens), the animator's speech layer on the device's clock, `mood` at `intensity`
// over the speech. The window closes 0.6 s after the sound ends (or when the user closes it).
fap::Status sayInWindow(const Scene& scene, anim::Animator animator, const Spoken& spoken,
                        std::optional<fap::Expression> mood, float intensity, bool null_audio,
                        const std::function<void(const std::string&)>& notice);

}  // namespace toon::app
