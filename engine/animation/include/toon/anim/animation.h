// Keyframed animations (Tinky §5): expressions at fractional times 0..1 over a duration.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "toon/base/result.h"
#include "toon/fap/expression_lines.h"
#include "toon/fap/frame.h"
#include "toon/fap/stream.h"

namespace toon::anim {

enum class Interpolation {
  linear,  // straight between keys (the papers')
  smooth,  // monotone cubic (Fritsch–Carlson): smooth, and never beyond the keys' range
};

// One key: an expression at fractional time t (0 = start, 1 = end).
struct Key {
  double t = 0.0;
  fap::Frame frame;    // the expression; every FAP sent
  std::string source;  // where it came from in the .anim: "FILE" or "FILE#LABEL"; empty = inline
  friend bool operator==(const Key&, const Key&) = default;
};

struct Animation {
  double duration = 1.0;  // seconds from fractional time 0 to 1
  Interpolation interpolation = Interpolation::linear;
  std::vector<Key> keys;  // in increasing t
  friend bool operator==(const Animation&, const Animation&) = default;
};

// The frame at `seconds` (clamped to the animation): low-level FAPs interpolated between the keys
// around it; the viseme and expression FAPs are the earlier key's. A pure function of time.
fap::Frame sample(const Animation& animation, double seconds);

// The frame of a stream at `seconds`: between frame k (at k / fps) and k + 1 the low-level values
// are interpolated; unsent FAPs hold their last values (the reader already filled them); the
// high-level FAPs and the mask are frame k's. Before the start: frame 0; after the end: the last.
fap::Frame sample(const fap::Stream& stream, double seconds);

// Frames at their own times on a clock, as a live connection sends them (the web page's FAP
// track on its audio clock): times in seconds, not decreasing; every frame holds every FAP
// (append fills the ones a frame did not send).
struct TimedTrack {
  std::vector<double> times;
  std::vector<fap::Frame> frames;  // frames[k] is shown from times[k]
};

// The frame of a timed track at `seconds`, interpolated as a stream's: between frames k and k + 1
// the low-level values are interpolated linearly and rounded; the high-level FAPs and the mask
// are frame k's. Before the first frame: the first; after the last: the last; empty: neutral.
fap::Frame sample(const TimedTrack& track, double seconds);

// Appends `sent` at `seconds`: a FAP whose mask bit is clear takes the previous frame's value
// (the neutral 0 before the first), as a .fap reader fills unsent FAPs. Refused (false, nothing
// appended) where `seconds` is not finite or lies before the last frame's time. Allocates only
// when the vectors outgrow their capacity.
bool append(TimedTrack& track, double seconds, const fap::Frame& sent);

// Drops the frames no sample at `seconds` or later needs: all before the last frame at or before
// `seconds`. Allocates nothing.
void dropBefore(TimedTrack& track, double seconds);

// Finds the expression lines a .anim names: (path relative to the .anim's folder) → lines.
using ExpressionResolver =
    std::function<base::Result<std::vector<fap::ExpressionLine>>(const std::string& path)>;

// Parses .anim text (docs/animation.md); `file` names it in errors, `resolve` reads the expression
// files its keys name, once per distinct name. Fails on the first problem with file:line:column,
// and at the caps of docs/formats.md: duration over 3600 s, over 10000 keys, over 256 files.
base::Result<Animation> parseAnimation(std::string_view text, std::string_view file,
                                       const ExpressionResolver& resolve);

// Reads a .anim file (at most 16 MiB); the expression files its keys name are read only from its
// folder or below it (no absolute path, no '..', no link out: base::resolveInside), 4 MiB each and
// 64 MiB in all, and an error never shows the bytes of a file outside it.
base::Result<Animation> readAnimation(const std::string& path);

// The text of an animation: keys with a source name it, the others carry their 68 values inline.
std::string animationText(const Animation& animation);

// Writes animationText(animation) atomically.
base::Status writeAnimation(const std::string& path, const Animation& animation);

}  // namespace toon::anim
