// fap::Stream, a sequence of FAP frames at a fixed rate, as in an MPEG-4 .fap file.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "toon/fap/frame.h"

namespace toon::fap {

// Frames at `fps`; frame k of `frames` is shown at time k / fps seconds and carries the file's
// frame number first_frame + k. version and name are the .fap header's first two fields, kept so
// that a file reads and writes back unchanged.
struct Stream {
  std::string version = "2.1";
  std::string name = "toonface";
  double fps = 25.0;
  int64_t first_frame = 0;
  std::vector<Frame> frames;

  friend bool operator==(const Stream&, const Stream&) = default;
};

// Seconds the stream lasts: frames / fps.
double duration(const Stream& stream);

}  // namespace toon::fap
