// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/render/video.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "toon/render/renderer.h"

extern char** environ;

namespace toon::render {
namespace {

namespace fs = std::filesystem;

std::string systemError(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

// The last non-empty line of a file (ffmpeg's reason for failing).
std::string lastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// Pipes frames into `ffmpeg -f rawvideo -i - …`, writing to a temporary file renamed at finish.
class FfmpegSink final : public FrameSink {
 public:
  ~FfmpegSink() override {
    if (pid_ > 0) {  // not finished: stop ffmpeg and leave nothing behind
      if (pipe_ >= 0) ::close(pipe_);
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      std::error_code ec;
      fs::remove(part_, ec);
    }
    std::error_code ec;
    fs::remove(log_, ec);
  }

  static fap::Result<std::unique_ptr<FrameSink>> open(const std::string& path,
                                                      const VideoFormat& f) {
    std::unique_ptr<FfmpegSink> s(new FfmpegSink());
    s->path_ = path;
    s->bytes_ = static_cast<size_t>(f.width) * static_cast<size_t>(f.height) * 3;
    const std::string ext = fs::path(path).extension().string();
    s->part_ = path + ".part" + ext;
    s->log_ = path + ".ffmpeg.log";
    char fps[32];
    std::snprintf(fps, sizeof fps, "%.6f", f.fps);
    std::vector<std::string> argv = {
        "ffmpeg",    "-nostdin", "-hide_banner",
        "-loglevel", "error",    "-y",
        "-f",        "rawvideo", "-pix_fmt",
        "rgb24",     "-s",       std::to_string(f.width) + "x" + std::to_string(f.height),
        "-r",        fps,        "-i",
        "-"};
    if (!f.audio_wav.empty()) {
      for (const char* a : {"-i", f.audio_wav.c_str()})
        argv.emplace_back(a);
    }
    for (const char* a : {"-map", "0:v"})
      argv.emplace_back(a);
    if (!f.audio_wav.empty()) {
      for (const char* a : {"-map", "1:a", "-c:a", "aac", "-b:a", "96k"})
        argv.emplace_back(a);
    }
    // H.264 in yuv420p plays everywhere; its sides must be even.
    for (const char* a :
         {"-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-vf",
          "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags", "+faststart"}) {
      argv.emplace_back(a);
    }
    argv.push_back(s->part_);

    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return fap::Error{path, 0, 0, systemError("pipe")};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
    posix_spawn_file_actions_addopen(&actions, 2, s->log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    std::vector<char*> cargv;
    for (std::string& a : argv)
      cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const int rc = ::posix_spawnp(&s->pid_, "ffmpeg", &actions, nullptr, cargv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    if (rc != 0) {
      ::close(fds[1]);
      s->pid_ = 0;
      return fap::Error{path, 0, 0,
                        "cannot start ffmpeg (" + std::string(std::strerror(rc)) +
                            "); install the Debian package ffmpeg, or write PNG frames into a "
                            "folder instead"};
    }
    s->pipe_ = fds[1];
    // A dying ffmpeg must give us an error on write, not kill us with SIGPIPE.
    ::signal(SIGPIPE, SIG_IGN);
    return std::unique_ptr<FrameSink>(std::move(s));
  }

  fap::Status write(const std::vector<uint8_t>& rgb) override {
    if (rgb.size() != bytes_) return fap::Error{path_, 0, 0, "frame of the wrong size"};
    const uint8_t* p = rgb.data();
    size_t left = rgb.size();
    while (left > 0) {
      const ssize_t n = ::write(pipe_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return fap::Error{path_, 0, 0, "ffmpeg stopped: " + lastLine(log_)};
      p += n;
      left -= static_cast<size_t>(n);
    }
    return fap::Ok{};
  }

  fap::Result<std::string> finish() override {
    ::close(pipe_);
    pipe_ = -1;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = 0;
    std::error_code ec;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      fs::remove(part_, ec);
      return fap::Error{path_, 0, 0, "ffmpeg failed: " + lastLine(log_)};
    }
    fs::rename(part_, path_, ec);
    if (ec) return fap::Error{path_, 0, 0, "cannot rename " + part_ + ": " + ec.message()};
    return path_;
  }

 private:
  FfmpegSink() = default;
  std::string path_, part_, log_;
  size_t bytes_ = 0;
  pid_t pid_ = 0;
  int pipe_ = -1;
};

// Numbered PNG frames in a folder, the audio copied in beside them.
class PngFolderSink final : public FrameSink {
 public:
  static fap::Result<std::unique_ptr<FrameSink>> open(const std::string& dir,
                                                      const VideoFormat& f) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return fap::Error{dir, 0, 0, "cannot make the folder: " + ec.message()};
    if (!f.audio_wav.empty()) {
      fs::copy_file(f.audio_wav, fs::path(dir) / "audio.wav", fs::copy_options::overwrite_existing,
                    ec);
      if (ec) return fap::Error{f.audio_wav, 0, 0, "cannot copy the audio: " + ec.message()};
    }
    std::unique_ptr<PngFolderSink> s(new PngFolderSink());
    s->dir_ = dir;
    s->format_ = f;
    return std::unique_ptr<FrameSink>(std::move(s));
  }

  fap::Status write(const std::vector<uint8_t>& rgb) override {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05lld.png", static_cast<long long>(frames_));
    if (fap::Status s =
            writePng((fs::path(dir_) / name).string(), format_.width, format_.height, rgb);
        !s) {
      return s;
    }
    ++frames_;
    return fap::Ok{};
  }

  fap::Result<std::string> finish() override { return dir_; }

 private:
  PngFolderSink() = default;
  std::string dir_;
  int64_t frames_ = 0;  // the next frame's number
  VideoFormat format_;
};

}  // namespace

bool ffmpegAvailable() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && ::access((dir + "/ffmpeg").c_str(), X_OK) == 0) return true;
  }
  return false;
}

bool isVideoPath(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".mp4" || ext == ".mkv" || ext == ".mov";
}

fap::Result<std::unique_ptr<FrameSink>> FrameSink::open(const std::string& path,
                                                        const VideoFormat& format) {
  if (!isVideoPath(path)) return PngFolderSink::open(path, format);
  if (!ffmpegAvailable()) {
    return fap::Error{path, 0, 0,
                      "ffmpeg is not installed (Debian package ffmpeg); give a folder instead of "
                      "a video file to get PNG frames and a WAV"};
  }
  return FfmpegSink::open(path, format);
}

namespace {

// TOON_PROGRESS=1 always, =0 never, otherwise where stderr is a terminal.
bool progressWanted() {
  const char* env = std::getenv("TOON_PROGRESS");
  const std::string mode = env != nullptr ? env : "";
  if (mode == "1") return true;
  if (mode == "0") return false;
  return ::isatty(2) != 0;
}

}  // namespace

Progress::Progress(std::string label, int64_t total)
    : label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      enabled_(progressWanted()) {}

Progress::~Progress() {
  finish();
}

void Progress::update(int64_t done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
  last_draw_ = now;
  drawn_ = true;
  const double share = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(share * 30.0);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = share > 0 ? elapsed * (1.0 - share) / share : 0.0;
  std::fprintf(stderr, "\r%s [%-30s] %3d%% %lld/%lld  %.0f s left ", label_.c_str(),
               std::string(static_cast<size_t>(filled), '#').c_str(),
               static_cast<int>(share * 100.0), static_cast<long long>(done),
               static_cast<long long>(total_), eta);
}

void Progress::finish() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
  enabled_ = false;
}

}  // namespace toon::render
