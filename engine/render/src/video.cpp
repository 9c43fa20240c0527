// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/render/video.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "toon/base/atomic_file.h"
#include "toon/base/temporary.h"
#include "toon/render/image.h"
#include "toon/render/renderer.h"

extern char** environ;

namespace toon::render {
namespace {

namespace fs = std::filesystem;

std::string systemError(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

// The last lines ffmpeg wrote to stderr, kept in memory (a full disk cannot lose them): at most
// kTailBytes, the oldest dropped first.
class StderrTail {
 public:
  static constexpr size_t kTailBytes = 4096;

  // Appends what the pipe holds now (non-blocking); false at its end.
  bool drain(int fd) {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
      text_.append(buf, static_cast<size_t>(n));
      if (text_.size() > kTailBytes) text_.erase(0, text_.size() - kTailBytes);
    }
  }

  // The last two non-empty lines, joined by " | " (one line for the CLI), or a note if none.
  std::string lastLines() const {
    std::vector<std::string> lines;
    size_t at = 0;
    while (at < text_.size()) {
      size_t end = text_.find('\n', at);
      if (end == std::string::npos) end = text_.size();
      std::string line = text_.substr(at, end - at);
      while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
        line.pop_back();
      if (!line.empty()) lines.push_back(line);
      at = end + 1;
    }
    if (lines.empty()) return "ffmpeg said nothing";
    std::string out;
    for (size_t i = lines.size() > 2 ? lines.size() - 2 : 0; i < lines.size(); ++i)
      out += (out.empty() ? "" : " | ") + lines[i];
    return out;
  }

 private:
  std::string text_;
};

// Why ffmpeg ended, from its wait status.
std::string howItEnded(int status) {
  if (WIFSIGNALED(status)) {
    return "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "ffmpeg ended before the frames did";
  if (WIFEXITED(status))
    return "ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  return "ffmpeg failed";
}

}  // namespace

void rgbToYuv420(const std::vector<uint8_t>& rgb, int width, int height,
                 std::vector<uint8_t>& yuv) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 3) {
    yuv.clear();  // not a picture of that size: nothing to convert
    return;
  }
  const auto w = static_cast<size_t>(width), h = static_cast<size_t>(height);
  const size_t ew = w + (w & 1), eh = h + (h & 1);
  yuv.resize(ew * eh + ew * eh / 2);
  uint8_t* y_plane = yuv.data();
  uint8_t* u_plane = y_plane + ew * eh;
  uint8_t* v_plane = u_plane + ew * eh / 4;
  // BT.709 in studio range (Y 16–235, Cb/Cr 16–240) in 8.8 fixed point. A row or column past an
  // odd side repeats the last one.
  for (size_t y = 0; y < h; ++y) {
    const uint8_t* p = rgb.data() + 3 * w * y;
    uint8_t* out = y_plane + ew * y;
    for (size_t x = 0; x < w; ++x) {
      out[x] = static_cast<uint8_t>(
          ((47 * p[3 * x] + 157 * p[3 * x + 1] + 16 * p[3 * x + 2] + 128) >> 8) + 16);
    }
    if (ew != w) out[w] = out[w - 1];
  }
  if (eh != h) std::copy_n(y_plane + ew * (h - 1), ew, y_plane + ew * h);
  // Each 2×2 block's chroma from its summed RGB (hence >> 10).
  for (size_t cy = 0; cy < eh / 2; ++cy) {
    const uint8_t* r0 = rgb.data() + 3 * w * (2 * cy);
    const uint8_t* r1 = rgb.data() + 3 * w * std::min(2 * cy + 1, h - 1);
    uint8_t* u = u_plane + ew / 2 * cy;
    uint8_t* v = v_plane + ew / 2 * cy;
    for (size_t cx = 0; cx < ew / 2; ++cx) {
      const size_t a = 3 * 2 * cx, b = 3 * std::min(2 * cx + 1, w - 1);
      const int r = r0[a] + r0[b] + r1[a] + r1[b];
      const int g = r0[a + 1] + r0[b + 1] + r1[a + 1] + r1[b + 1];
      const int bl = r0[a + 2] + r0[b + 2] + r1[a + 2] + r1[b + 2];
      u[cx] = static_cast<uint8_t>((-26 * r - 86 * g + 112 * bl + (128 << 10) + 512) >> 10);
      v[cx] = static_cast<uint8_t>((112 * r - 102 * g - 10 * bl + (128 << 10) + 512) >> 10);
    }
  }
}

namespace {

// Pipes frames into `ffmpeg -f rawvideo -i - …`, as YUV 4:2:0 (converted on the sink's thread:
// half the bytes of RGB through the pipe, and ffmpeg's own conversion cost it a third of its time).
// Everything on the way (the audio WAV, the part being encoded) lies in a private temporary folder
// beside the target, removed at the end or by SIGINT/SIGTERM/SIGHUP; the finished file is renamed
// over the target, which stays as it was until then. ffmpeg's stderr comes back through a pipe and
// its last lines name what went wrong.
class FfmpegSink final : public FrameSink {
 public:
  ~FfmpegSink() override {
    if (pid_ > 0) {  // not finished: stop ffmpeg; the temporary folder goes with it
      if (pipe_ >= 0) ::close(pipe_);
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      if (temp_) temp_->setChild(0);  // reaped: the folder's removal must not kill its pid again
    }
    if (err_ >= 0) ::close(err_);
  }

  static base::Result<std::unique_ptr<FrameSink>> open(const std::string& path,
                                                       const VideoFormat& f) {
    std::unique_ptr<FfmpegSink> s(new FfmpegSink());
    s->path_ = path;
    s->width_ = f.width;
    s->height_ = f.height;
    // As base::writeFileAtomic does: a link is written through, to the file it leads to (the
    // temporary folder goes beside that file, so the rename stays on one file system), and a
    // folder, a device or a FIFO there (or at the end of a link) is refused, not replaced.
    auto target = base::saveTarget(path);
    if (!target) return target.error();
    s->target_ = target.value().path;
    const fs::path t(s->target_);
    const fs::path dir = t.parent_path().empty() ? fs::path(".") : t.parent_path();
    auto temp =
        base::Temporary::createFolder((dir / ("." + t.filename().string() + ".tmp-")).string());
    if (!temp) {
      return base::Error{path, 0, 0,
                         "cannot make a temporary folder beside it: " + temp.error().message};
    }
    s->temp_.emplace(std::move(temp.value()));
    const std::string ext = fs::path(path).extension().string();
    s->part_ = s->temp_->path() + "/part" + ext;
    std::string wav;
    if (f.write_audio) {
      wav = s->temp_->path() + "/audio.wav";
      if (base::Status st = f.write_audio(wav); !st) return st.error();
    }
    char fps[32];
    std::snprintf(fps, sizeof fps, "%.6f", f.fps);
    // The input tagged BT.709 in studio range (ffmpeg carries the tags into the stream), so that
    // players convert it back as it was made: untagged, many guess BT.601 below 720 lines and
    // BT.709 above.
    const int ew = f.width + (f.width & 1), eh = f.height + (f.height & 1);
    std::vector<std::string> argv = {"ffmpeg",    "-nostdin", "-hide_banner",
                                     "-loglevel", "error",    "-y"};
    for (const char* a :
         {"-f", "rawvideo", "-pix_fmt", "yuv420p", "-color_range", "tv", "-colorspace", "bt709",
          "-color_primaries", "bt709", "-color_trc", "bt709"}) {
      argv.emplace_back(a);
    }
    for (const std::string& a :
         {std::string("-s"), std::to_string(ew) + "x" + std::to_string(eh), std::string("-r"),
          std::string(fps), std::string("-i"), std::string("-")}) {
      argv.push_back(a);
    }
    if (!wav.empty()) {
      for (const char* a : {"-i", wav.c_str()})
        argv.emplace_back(a);
    }
    for (const char* a : {"-map", "0:v"})
      argv.emplace_back(a);
    if (!wav.empty()) {
      for (const char* a : {"-map", "1:a", "-c:a", "aac", "-b:a", "96k"})
        argv.emplace_back(a);
    }
    // H.264 in yuv420p plays everywhere; its sides are even (rgbToYuv420 repeats the last row or
    // column of an odd side).
    for (const char* a : {"-c:v", "libx264", "-preset", "veryfast", "-crf", "20"}) {
      argv.emplace_back(a);
    }
    for (const char* a : {"-movflags", "+faststart"})
      argv.emplace_back(a);
    argv.push_back(s->part_);

    int in[2], err[2];
    if (::pipe2(in, O_CLOEXEC) != 0) return base::Error{path, 0, 0, systemError("pipe")};
    if (::pipe2(err, O_CLOEXEC) != 0) {
      ::close(in[0]);
      ::close(in[1]);
      return base::Error{path, 0, 0, systemError("pipe")};
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 0);
    posix_spawn_file_actions_adddup2(&actions, err[1], 2);
    std::vector<char*> cargv;
    for (std::string& a : argv)
      cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const int rc = ::posix_spawnp(&s->pid_, "ffmpeg", &actions, nullptr, cargv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]);
    ::close(err[1]);
    if (rc != 0) {
      ::close(in[1]);
      ::close(err[0]);
      s->pid_ = 0;
      return base::Error{path, 0, 0,
                         "cannot start ffmpeg (" + std::string(std::strerror(rc)) +
                             "); install the Debian package ffmpeg, or write PNG frames into a "
                             "folder instead"};
    }
    s->temp_->setChild(s->pid_);
    s->pipe_ = in[1];
    s->err_ = err[0];
    // Room in the pipe for a whole frame where the system allows it (Linux: up to 1 MiB unless
    // raised), so that ffmpeg reads the next frame while it encodes this one.
    const size_t frame_bytes = static_cast<size_t>(ew) * static_cast<size_t>(eh) * 3 / 2;
    ::fcntl(s->pipe_, F_SETPIPE_SZ, static_cast<int>(std::min<size_t>(frame_bytes, 1u << 20)));
    ::fcntl(s->err_, F_SETFL, ::fcntl(s->err_, F_GETFL) | O_NONBLOCK);
    // A dying ffmpeg must give us an error on write, not kill us with SIGPIPE.
    ::signal(SIGPIPE, SIG_IGN);
    return std::unique_ptr<FrameSink>(std::move(s));
  }

  base::Status write(const std::vector<uint8_t>& rgb) override {
    if (rgb.size() != static_cast<size_t>(width_) * static_cast<size_t>(height_) * 3)
      return base::Error{path_, 0, 0, "frame of the wrong size"};
    if (pid_ <= 0) return base::Error{path_, 0, 0, "ffmpeg has already stopped"};
    rgbToYuv420(rgb, width_, height_, yuv_);
    const uint8_t* p = yuv_.data();
    size_t left = yuv_.size();
    while (left > 0) {
      // Wait until ffmpeg takes more frame bytes, reading what it says meanwhile, so neither of
      // us blocks on a full pipe.
      pollfd fds[2] = {{pipe_, POLLOUT, 0}, {err_, POLLIN, 0}};
      const int ready = ::poll(fds, err_ >= 0 ? 2 : 1, -1);
      if (ready < 0 && errno == EINTR) continue;
      if (err_ >= 0 && (fds[1].revents & (POLLIN | POLLHUP)) != 0 && !tail_.drain(err_)) {
        ::close(err_);
        err_ = -1;
      }
      if ((fds[0].revents & (POLLOUT | POLLERR | POLLHUP)) == 0) continue;
      const ssize_t n = ::write(pipe_, p, left);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) return stopped();
      p += n;
      left -= static_cast<size_t>(n);
    }
    ++frames_;
    return base::Ok{};
  }

  base::Result<std::string> finish() override {
    if (pid_ <= 0) return base::Error{path_, 0, 0, "ffmpeg has already stopped"};
    ::close(pipe_);
    pipe_ = -1;
    const int status = reap();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      return base::Error{
          path_, 0, 0,
          howItEnded(status) + ": " + tail_.lastLines() + "; " + path_ + " is unchanged"};
    }
    // A replaced video keeps its permission bits (a private 0600 take stays private). What is
    // there now is checked again: a FIFO or a folder put there while the video was made is not
    // replaced either.
    auto target = base::saveTarget(path_);
    if (!target) return target.error();
    if (target.value().path != target_) {
      return base::Error{path_, 0, 0, "changed while the video was made; not replaced"};
    }
    ::chmod(part_.c_str(), target.value().mode);
    if (::rename(part_.c_str(), target_.c_str()) != 0) {
      return base::Error{path_, 0, 0, systemError("cannot rename the finished video into place")};
    }
    return path_;
  }

 private:
  FfmpegSink() = default;

  // Reads the rest of ffmpeg's stderr and waits for it to end; its wait status.
  int reap() {
    if (err_ >= 0) {
      ::fcntl(err_, F_SETFL, ::fcntl(err_, F_GETFL) & ~O_NONBLOCK);
      tail_.drain(err_);
      ::close(err_);
      err_ = -1;
    }
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = 0;
    temp_->setChild(0);
    return status;
  }

  // The error for ffmpeg gone while frames were still coming.
  base::Error stopped() {
    ::close(pipe_);
    pipe_ = -1;
    const int status = reap();
    return base::Error{path_, 0, 0,
                       howItEnded(status) + " after " + std::to_string(frames_) +
                           " frames: " + tail_.lastLines() + "; " + path_ + " is unchanged"};
  }

  std::string path_, part_;
  std::string target_;  // the file replaced: path_, or the file a link at path_ leads to
  std::optional<base::Temporary> temp_;  // removed with its files once ~FfmpegSink stopped ffmpeg
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> yuv_;  // the frame as piped
  int64_t frames_ = 0;
  pid_t pid_ = 0;
  int pipe_ = -1;  // ffmpeg's stdin
  int err_ = -1;   // ffmpeg's stderr
  StderrTail tail_;
};

// Whether `name` is a file a folder take writes: frame_NNNNN.png (five digits or more) or
// audio.wav, or one of their temporaries ("NAME.tmp-XXXXXX", left by a save that was killed).
bool isTakeFile(const std::string& name) {
  std::string_view n = name;
  if (const size_t at = n.rfind(".tmp-"); at != std::string_view::npos && n.size() == at + 11)
    n = n.substr(0, at);
  if (n == "audio.wav") return true;
  if (!n.starts_with("frame_") || !n.ends_with(".png")) return false;
  const std::string_view digits = n.substr(6, n.size() - 10);
  return digits.size() >= 5 &&
         std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Why the folder `path` is not a take's, to be replaced: the first thing in it that is not a take's
// file (a subfolder, a link, a file of another name); nothing where every entry is one.
std::optional<std::string> notATake(const std::string& path) {
  std::error_code ec;
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string file = it->path().filename().string();
    std::error_code type;
    if (!isTakeFile(file) || it->is_symlink(type) || !it->is_regular_file(type)) {
      return "holds " + file +
             ", which is not a take's frame or sound; not replaced (give an empty folder, a "
             "take's folder or a new name)";
    }
  }
  if (ec) return "cannot read the folder: " + ec.message();
  return std::nullopt;
}

// Numbered PNG frames in a folder, the audio beside them. The take is made in a fresh folder
// beside the target (".NAME.tmp-XXXXXX", registered with base::Temporary so that a signal removes
// it) and replaces the target folder at finish(), in one rename (an exchange where a folder is
// there already; the older take's files are then removed with the temporary). A folder that holds
// anything but a take's files (frame_NNNNN.png, audio.wav) is refused at open: nothing the user
// put there is removed. A link to a folder is written through, as with files.
class PngFolderSink final : public FrameSink {
 public:
  static base::Result<std::unique_ptr<FrameSink>> open(const std::string& dir,
                                                       const VideoFormat& f) {
    std::string name = dir;
    while (name.size() > 1 && name.back() == '/')
      name.pop_back();
    auto target = base::saveTarget(name, true);
    if (!target) return base::Error{dir, 0, 0, target.error().message};
    std::unique_ptr<PngFolderSink> s(new PngFolderSink());
    s->dir_ = dir;
    s->target_ = target.value();
    if (s->target_.exists) {
      if (auto why = notATake(s->target_.path)) return base::Error{dir, 0, 0, *why};
    }
    const fs::path t(s->target_.path);
    const fs::path parent = t.parent_path().empty() ? fs::path(".") : t.parent_path();
    std::error_code made;
    fs::create_directories(parent, made);  // as a new folder's parents were made before
    if (made) return base::Error{dir, 0, 0, "cannot make the folder: " + made.message()};
    auto temp =
        base::Temporary::createFolder((parent / ("." + t.filename().string() + ".tmp-")).string());
    if (!temp) {
      return base::Error{dir, 0, 0,
                         "cannot make a temporary folder beside it: " + temp.error().message};
    }
    s->temp_.emplace(std::move(temp.value()));
    if (f.write_audio) {
      if (base::Status st = f.write_audio(s->temp_->path() + "/audio.wav"); !st) return st.error();
    }
    s->format_ = f;
    return std::unique_ptr<FrameSink>(std::move(s));
  }

  base::Status write(const std::vector<uint8_t>& rgb) override {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%05lld.png", static_cast<long long>(frames_));
    if (base::Status s = writeImage(temp_->path() + name, Image{format_.width, format_.height, rgb},
                                    ImageFormat::png);
        !s) {
      return s;
    }
    ++frames_;
    return base::Ok{};
  }

  base::Result<std::string> finish() override {
    const std::string& tmp = temp_->path();
    // Looked at again: what the user put in the folder while the take was made stays there.
    if (auto why = notATake(target_.path); why && ::access(target_.path.c_str(), F_OK) == 0)
      return base::Error{dir_, 0, 0, *why};
    ::chmod(tmp.c_str(), target_.mode);
    // Exchanged with the older take (which the temporary's removal then takes away), or renamed
    // into place where there is none; either way a reader sees one whole take.
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target_.path.c_str(), RENAME_EXCHANGE) == 0)
      return dir_;
    if (errno == ENOENT || errno == EINVAL) {
      // No folder there (or a file system without exchange: the older take's files go first, and
      // the emptied folder is replaced).
      if (errno == EINVAL) {
        std::error_code ec;
        for (fs::directory_iterator it(target_.path, ec), end; !ec && it != end; it.increment(ec)) {
          if (isTakeFile(it->path().filename().string())) fs::remove(it->path(), ec);
        }
      }
      if (::rename(tmp.c_str(), target_.path.c_str()) == 0) {
        temp_->release();
        return dir_;
      }
    }
    return base::Error{dir_, 0, 0, systemError("cannot move the finished frames into place")};
  }

 private:
  PngFolderSink() = default;
  std::string dir_;                      // as given
  base::SaveTarget target_;              // the folder replaced (a link's target), and its modes
  std::optional<base::Temporary> temp_;  // the frames on their way; the older take after finish
  int64_t frames_ = 0;                   // the next frame's number
  VideoFormat format_;
};

// Hands frames to a thread that finishes them (VideoFormat::prepare) and writes them into the sink
// it wraps, so that the next frame is drawn while this one is filtered and piped to ffmpeg (which
// takes a frame only as fast as it encodes) or encoded as PNG. At most kSlots frames wait; their
// buffers are reused, so after the first frames nothing is allocated. The thread's first error
// comes back from the next write or from finish.
class QueuedSink final : public FrameSink {
 public:
  QueuedSink(std::unique_ptr<FrameSink> inner,
             std::function<void(std::vector<uint8_t>& frame)> prepare)
      : inner_(std::move(inner)), prepare_(std::move(prepare)), worker_([this] { run(); }) {}

  ~QueuedSink() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    worker_.join();
  }

  base::Status write(const std::vector<uint8_t>& rgb) override {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return queued_ < kSlots || error_; });
    if (error_) return *error_;
    slots_[(head_ + queued_) % kSlots].assign(rgb.begin(), rgb.end());
    ++queued_;
    changed_.notify_all();
    return base::Ok{};
  }

  base::Result<std::string> finish() override {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return queued_ == 0 || error_; });
      if (error_) return *error_;
    }
    return inner_->finish();  // the thread waits for frames that will not come
  }

 private:
  static constexpr size_t kSlots = 2;

  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [&] { return stop_ || (queued_ > 0 && !error_); });
      if (stop_) return;  // frames still waiting belong to an abandoned video
      std::vector<uint8_t>& frame = slots_[head_];
      lock.unlock();  // the slot stays ours until queued_ drops
      if (prepare_) prepare_(frame);
      base::Status s = inner_->write(frame);
      lock.lock();
      if (!s) error_ = s.error();
      head_ = (head_ + 1) % kSlots;
      --queued_;
      changed_.notify_all();
    }
  }

  std::unique_ptr<FrameSink> inner_;
  std::function<void(std::vector<uint8_t>& frame)> prepare_;  // run on the worker only
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<uint8_t> slots_[kSlots];
  size_t head_ = 0, queued_ = 0;  // the oldest waiting frame's slot; how many wait
  std::optional<base::Error> error_;
  bool stop_ = false;
  std::thread worker_;  // last: it starts once the rest is ready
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

base::Result<std::unique_ptr<FrameSink>> FrameSink::open(const std::string& path,
                                                         const VideoFormat& format, SinkKind kind) {
  auto queued = [&format](base::Result<std::unique_ptr<FrameSink>> sink)
      -> base::Result<std::unique_ptr<FrameSink>> {
    if (!sink) return sink.error();
    return std::unique_ptr<FrameSink>(
        std::make_unique<QueuedSink>(std::move(sink.value()), format.prepare));
  };
  if (kind == SinkKind::png_folder) return queued(PngFolderSink::open(path, format));
  if (!ffmpegAvailable()) {
    return base::Error{path, 0, 0,
                       "ffmpeg is not installed (Debian package ffmpeg); give a folder instead of "
                       "a video file to get PNG frames and a WAV"};
  }
  return queued(FfmpegSink::open(path, format));
}

namespace {

bool progressForced() {
  const char* env = std::getenv("TOON_PROGRESS");
  return env != nullptr && std::string(env) == "1";
}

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
      enabled_(progressWanted()),
      forced_(progressForced()) {}

Progress::~Progress() {
  finish();
}

void Progress::update(int64_t done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!forced_ && now - start_ < std::chrono::seconds(1)) return;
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
