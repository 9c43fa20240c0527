// The take writers beyond video and frames, each for one TakeFormat (take.cpp chooses).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "toon/app/take.h"

namespace toon::app {

// The take's FAP stream with every frame sending every FAP that any frame sends (FAP 1 and 2
// included), values as the frames hold them.
fap::Stream fullFrameStream(const Take& take);

// Writes the take's mouth cues (TSV or JSON by `format`) to `path`; result.frames = cues.
base::Status writeCues(const Take& take, const std::string& path, TakeFormat format,
                       TakeResult& result);

// Writes the take as an animated .glb to `path`.
base::Status writeGlb(const Take& take, const std::string& path, TakeResult& result);

// Writes the take as a self-contained HTML player to `path`.
base::Status writeHtml(const Take& take, const std::string& path, TakeResult& result);

// The take's face with its morph targets and animation, as .glb bytes.
base::Result<std::string> takeGlbBytes(const Take& take, int64_t& frames);

}  // namespace toon::app
