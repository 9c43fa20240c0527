// Moving pictures out: MP4 (H.264, AAC when audio is given) by piping raw RGB frames to ffmpeg,
// or a folder of numbered PNG frames (with the audio copied beside them) where a folder is asked
// for or ffmpeg is missing. A progress bar on stderr for anything longer than a second.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "toon/base/result.h"

namespace toon::render {

// Whether `ffmpeg` is on the PATH.
bool ffmpegAvailable();

struct VideoFormat {
  int width = 640;
  int height = 480;
  double fps = 25.0;
  // Writes the sound as a WAV file at the path given (in the video's private temporary folder,
  // or audio.wav in a PNG folder), muxed in as AAC; empty: no sound.
  std::function<base::Status(const std::string& wav_path)> write_audio;
  // Finishes each frame in place on the sink's own thread before it is written, so that the work
  // overlaps the drawing of the next (render::finishPicture on Renderer::readRaw's picture); empty:
  // frames come finished.
  std::function<void(std::vector<uint8_t>& frame)> prepare;
};

// What a frame sink writes: the caller chooses (app::takeFormat, by the name it was given).
enum class SinkKind {
  video,       // one video file through ffmpeg, its container named by the path (.mp4, .mkv, .mov)
  png_folder,  // a folder of PNGs, frame_00000.png, …, and audio.wav beside them
};

// Where frames go: a video file or a folder of PNGs, as `kind` says. A video is made in a private
// temporary folder beside its path (".NAME.tmp-XXXXXX", removed at the end, when the sink is
// dropped unfinished, and on SIGINT, SIGTERM or SIGHUP) and renamed over the path by finish();
// until then an old file there stays as it was. Errors from ffmpeg carry the last lines it wrote to
// stderr. Frames are handed to a thread of the sink's own that pipes or encodes them while the next
// one is drawn (two wait at most), so an error may come back one or two frames late, or from
// finish().
class FrameSink {
 public:
  // Opens a sink of `kind` at `path`; a video without ffmpeg fails naming the Debian package.
  static base::Result<std::unique_ptr<FrameSink>> open(const std::string& path,
                                                       const VideoFormat& format, SinkKind kind);
  virtual ~FrameSink() = default;
  // Appends one frame, width × height × 3 bytes, top row first (once the format's prepare has run
  // on it).
  virtual base::Status write(const std::vector<uint8_t>& rgb) = 0;
  // Completes the output (an MP4 appears at its path only now, whole); the path written.
  virtual base::Result<std::string> finish() = 0;
};

// An RGB picture (width × height × 3, top row first) as planar YUV 4:2:0 — BT.709, studio range
// — what a video's sink pipes to ffmpeg. Odd sides are made even by repeating the last row or
// column; `yuv` is resized to the Y plane and the two quarter-size chroma planes (emptied where
// `rgb` is not width × height × 3 bytes).
void rgbToYuv420(const std::vector<uint8_t>& rgb, int width, int height, std::vector<uint8_t>& yuv);

// Whether a path names a video file (.mp4, .mkv or .mov) rather than a folder of frames: the
// names app::takeFormat gives a video sink.
bool isVideoPath(const std::string& path);

// A one-line progress bar on stderr: where stderr is a terminal, drawn once the work has taken a
// second (a short render stays quiet); with TOON_PROGRESS=1 always, from the first frame; never
// with TOON_PROGRESS=0 (toonface --progress always|never sets it).
class Progress {
 public:
  Progress(std::string label, int64_t total);
  ~Progress();
  void update(int64_t done);
  void finish();

 private:
  std::string label_;
  int64_t total_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
  bool enabled_;
  bool forced_;  // TOON_PROGRESS=1: no second's grace
  bool drawn_ = false;
};

}  // namespace toon::render
