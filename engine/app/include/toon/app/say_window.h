// Speech heard live: the clock of a sound output, and a spoken text said aloud in a window.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "toon/anim/animator.h"
#include "toon/anim/clock.h"
#include "toon/app/scene.h"
#include "toon/audio/output.h"
#include "toon/base/result.h"
#include "toon/talk/spoken.h"

namespace toon::app {

// The clock of a sound output: the frames it consumed less its latency, in seconds. The output
// must outlive the clock.
anim::AudioClock audioClock(const audio::Output& output);

// Says `spoken` aloud in a window on the scene, live: the sound through the audio device (the
// null sink where there is none, or with `null_audio`; `notice` gets the line saying which before
// the window opens), the animator's speech layer on the device's clock, `mood` at `intensity`
// over the speech. The window closes 0.6 s after the sound ends (or when the user closes it).
base::Status sayInWindow(const Scene& scene, anim::Animator animator, const talk::Spoken& spoken,
                         std::optional<fap::Expression> mood, float intensity, bool null_audio,
                         const std::function<void(const std::string&)>& notice);

}  // namespace toon::app
