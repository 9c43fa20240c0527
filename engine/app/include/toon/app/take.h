// Writing a take — the face's animation over a stretch of time, with or without its sound — to a
// file whose kind is chosen by the name, in this one place (say, play and the chat's turns all
// write through it).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "toon/app/player.h"
#include "toon/app/scene.h"
#include "toon/audio/wav.h"
#include "toon/base/result.h"
#include "toon/render/renderer.h"
#include "toon/speech/synthesizer.h"

namespace toon::app {

enum class TakeFormat {
  video,   // .mp4, .mkv, .mov: H.264 (+ AAC where there is sound) through ffmpeg
  frames,  // a folder (a name ending in '/', or an existing folder): frame_00000.png… + audio.wav
  wav,     // .wav: the sound alone
  fap,     // .fap: the FAP stream at the take's frame rate (MPEG-4 ASCII FAP), every frame sending
           // every FAP the take moves (players such as Xface reset unsent FAPs to neutral)
  glb,     // .glb: the face as binary glTF 2.0 with morph targets and an animation playing the
           // take; its sound beside it (.wav of the same name: glTF carries none)
  html,    // .html: one self-contained page playing the take with its sound (three.js inlined)
  cues_tsv,   // .tsv: Rhubarb Lip Sync's mouth cues, "start<TAB>shape" lines; sound beside (.wav)
  cues_json,  // .json: the same cues as Rhubarb's JSON; sound beside (.wav)
};

// The format of a take written to `path`; any other name is an error listing the formats (a
// folder is never made from a name that merely lacks a known extension).
base::Result<TakeFormat> takeFormat(const std::string& path);

struct Take {
  const Scene* scene = nullptr;       // the face; needed for video and frames
  Sampler sample;                     // the frame at a time; needed for all but wav
  double duration = 0.0;              // seconds: round(duration × fps) frames
  double fps = 25.0;                  // frames per second
  const audio::Pcm* sound = nullptr;  // needed for wav; muxed into a video, beside frames
  render::RenderOptions render;       // size, background
  std::string label = "take";         // the progress bar's
  bool current_context = false;       // draw in the GL context current on this thread
};

struct TakeResult {
  std::string path;  // what was written
  TakeFormat format = TakeFormat::video;
  int64_t frames = 0;        // 0 for wav; cues for tsv and json
  std::string sound_beside;  // the .wav written beside a glb or cues, or ""
};

// The path of the sound written beside a take at `path`: the same name ending in .wav.
std::string soundBeside(const std::string& path);

// Writes the take to `path` in the format its name asks for.
base::Result<TakeResult> writeTake(const Take& take, const std::string& path);

// Where a take goes when the user named no output and there is no display to play it in:
// toonface-out/STEM.mp4, or the folder toonface-out/STEM/ of PNG frames where ffmpeg is missing
// (toonface-out is made in the current folder). nullopt where there is a display.
std::optional<std::string> headlessTakePath(const std::string& stem);

// An utterance's audio as a take's sound.
audio::Pcm pcmOf(const speech::Utterance& utterance);

// One line saying what was written: "x.mp4: 52 frames at 25 fps (2.08 s), with sound".
std::string takeSummary(const Take& take, const TakeResult& result);

}  // namespace toon::app
