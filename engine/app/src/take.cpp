// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/take.h"

#include <cstdio>
#include <filesystem>

#include "take_writers.h"
#include "toon/fap/fap_file.h"
#include "toon/render/video.h"
#include "toon/render/window.h"

namespace toon::app {

base::Result<TakeFormat> takeFormat(const std::string& path) {
  if (path.empty()) return base::Error{path, 0, 0, "an empty output name"};
  if (path.back() == '/') return TakeFormat::frames;
  // The name's extension comes first: a folder (or FIFO, or device) called take.mp4 is refused by
  // the video writer, not filled with frames.
  if (render::isVideoPath(path)) return TakeFormat::video;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".wav") return TakeFormat::wav;
  if (ext == ".fap") return TakeFormat::fap;
  if (ext == ".glb") return TakeFormat::glb;
  if (ext == ".html") return TakeFormat::html;
  if (ext == ".tsv") return TakeFormat::cues_tsv;
  if (ext == ".json") return TakeFormat::cues_json;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return TakeFormat::frames;
  return base::Error{path, 0, 0,
                     "unknown output format" + (ext.empty() ? std::string() : " '" + ext + "'") +
                         ": give .mp4, .mkv or .mov (video with sound), .wav (the sound), .fap "
                         "(the FAP stream), .glb (animated glTF), .html (a web page that plays "
                         "it), .tsv or .json (Rhubarb mouth cues) or a folder name ending in / "
                         "(PNG frames + audio.wav)"};
}

fap::Stream fullFrameStream(const Take& take) {
  fap::Stream stream = sampledStream(take.sample, take.duration, take.fps);
  std::bitset<fap::kFapCount> moved;
  for (const fap::Frame& f : stream.frames)
    moved |= f.mask;
  for (fap::Frame& f : stream.frames)
    f.mask = moved;
  return stream;
}

base::Result<TakeResult> writeTake(const Take& take, const std::string& path) {
  auto format = takeFormat(path);
  if (!format) return format.error();
  TakeResult result{path, format.value(), 0, {}};
  switch (format.value()) {
    case TakeFormat::wav:
      if (take.sound == nullptr) return base::Error{path, 0, 0, "this take has no sound to write"};
      if (base::Status s = audio::writeWav(path, *take.sound); !s) return s.error();
      return result;
    case TakeFormat::fap: {
      const fap::Stream stream = fullFrameStream(take);
      result.frames = static_cast<int64_t>(stream.frames.size());
      if (base::Status s = fap::writeFap(path, stream); !s) return s.error();
      return result;
    }
    case TakeFormat::cues_tsv:
    case TakeFormat::cues_json:
      if (base::Status s = writeCues(take, path, format.value(), result); !s) return s.error();
      return result;
    case TakeFormat::glb:
      if (base::Status s = writeGlb(take, path, result); !s) return s.error();
      return result;
    case TakeFormat::html:
      if (base::Status s = writeHtml(take, path, result); !s) return s.error();
      return result;
    case TakeFormat::video:
    case TakeFormat::frames:
      break;
  }
  if (take.scene == nullptr) return base::Error{path, 0, 0, "this take has no face to render"};
  OfflineJob job;
  job.duration = take.duration;
  job.fps = take.fps;
  job.out = path;
  job.out_kind =
      format.value() == TakeFormat::video ? render::SinkKind::video : render::SinkKind::png_folder;
  job.sound = take.sound;
  job.render = take.render;
  job.label = take.label;
  job.current_context = take.current_context;
  auto r = renderOffline(*take.scene, take.sample, job);
  if (!r) return r.error();
  result.path = r.value().path;
  result.frames = r.value().frames;
  return result;
}

std::string soundBeside(const std::string& path) {
  return std::filesystem::path(path).replace_extension(".wav").string();
}

std::string takeSummary(const Take& take, const TakeResult& result) {
  char buf[160];
  if (result.format == TakeFormat::wav) {
    std::snprintf(buf, sizeof buf, ": %.2f s at %d Hz", take.sound->seconds(),
                  take.sound->sample_rate);
  } else if (result.format == TakeFormat::cues_tsv || result.format == TakeFormat::cues_json) {
    std::snprintf(buf, sizeof buf, ": %lld mouth cues over %.2f s",
                  static_cast<long long>(result.frames), take.duration);
  } else if (result.format == TakeFormat::html) {
    std::snprintf(buf, sizeof buf, ": a player of %lld frames at %g fps (%.2f s)%s",
                  static_cast<long long>(result.frames), take.fps, take.duration,
                  take.sound != nullptr ? ", with sound" : "");
  } else {
    std::snprintf(buf, sizeof buf, ": %lld frames at %g fps (%.2f s)%s",
                  static_cast<long long>(result.frames), take.fps, take.duration,
                  take.sound != nullptr && result.format != TakeFormat::fap ? ", with sound" : "");
  }
  std::string line = result.path + buf;
  if (!result.sound_beside.empty()) {
    line += "; the sound is beside it in " + result.sound_beside + " (" +
            (result.format == TakeFormat::glb ? "glTF carries" : "mouth cues carry") + " no sound)";
  }
  return line;
}

std::optional<std::string> headlessTakePath(const std::string& stem) {
  if (render::displayAvailable()) return std::nullopt;
  std::error_code ec;
  std::filesystem::create_directories("toonface-out", ec);
  return "toonface-out/" + stem + (render::ffmpegAvailable() ? ".mp4" : "/");
}

audio::Pcm pcmOf(const speech::Utterance& u) {
  return audio::Pcm{u.sample_rate, 1, u.pcm};
}

}  // namespace toon::app
