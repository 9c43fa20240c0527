// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/audio/output.h"

#include <rtaudio/RtAudio.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

namespace toon::audio {

double Output::seconds() const {
  const int64_t f = framesConsumed() - latencyFrames();
  return f > 0 ? static_cast<double>(f) / sample_rate_ : 0.0;
}

namespace {

// Samples at absolute device frames, in a ring: the producer writes [start, start + n) and then
// publishes the end; the consumer plays frames below the published end and silence beyond it.
class Ring : public Output {
 public:
  int64_t enqueue(std::span<const int16_t> pcm) override {
    const int64_t n = static_cast<int64_t>(pcm.size());
    // Never before what the device may be reading now: one buffer ahead of it.
    int64_t start = std::max(written_.load(std::memory_order_relaxed),
                             consumed_.load(std::memory_order_acquire) + margin_);
    // Wait for room (only replies longer than the ring's three minutes wait).
    while (start + n - consumed_.load(std::memory_order_acquire) > kCapacity) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      start = std::max(start, consumed_.load(std::memory_order_acquire) + margin_);
    }
    // Silence over any gap between the old end and the new start.
    for (int64_t f = std::max(written_.load(std::memory_order_relaxed),
                              consumed_.load(std::memory_order_acquire));
         f < start; ++f) {
      ring_[static_cast<size_t>(f % kCapacity)] = 0;
    }
    for (int64_t i = 0; i < n; ++i)
      ring_[static_cast<size_t>((start + i) % kCapacity)] = pcm[static_cast<size_t>(i)];
    written_.store(start + n, std::memory_order_release);
    return start;
  }
  int64_t framesConsumed() const override { return consumed_.load(std::memory_order_acquire); }
  int64_t latencyFrames() const override { return latency_.load(std::memory_order_relaxed); }
  void clear() override {
    written_.store(consumed_.load(std::memory_order_acquire) + margin_, std::memory_order_release);
  }

 protected:
  static constexpr int64_t kCapacity = int64_t{1} << 22;
  // The consumer side: n frames into out (or dropped where out is null); real-time safe.
  void pull(int16_t* out, int64_t n) {
    const int64_t c = consumed_.load(std::memory_order_relaxed);
    const int64_t w = written_.load(std::memory_order_acquire);
    if (out != nullptr) {
      for (int64_t i = 0; i < n; ++i)
        out[i] = c + i < w ? ring_[static_cast<size_t>((c + i) % kCapacity)] : int16_t{0};
    }
    consumed_.store(c + n, std::memory_order_release);
  }
  std::vector<int16_t> ring_ = std::vector<int16_t>(static_cast<size_t>(kCapacity));
  std::atomic<int64_t> consumed_{0}, written_{0}, latency_{0};
  int64_t margin_ = 1024;
};

// Consumes at real-time pace on its own thread; plays nothing.
class NullOutput final : public Ring {
 public:
  explicit NullOutput(int rate) {
    sample_rate_ = rate;
    null_ = true;
    margin_ = rate / 100;
    thread_ = std::thread([this] {
      const auto start = std::chrono::steady_clock::now();
      while (!stop_.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const auto target = static_cast<int64_t>(elapsed * sample_rate_);
        const int64_t c = consumed_.load(std::memory_order_relaxed);
        if (target > c) pull(nullptr, target - c);
      }
    });
  }
  ~NullOutput() override {
    stop_.store(true);
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class RtOutput final : public Ring {
 public:
  static int callback(void* out, void* /*in*/, unsigned frames, double /*time*/,
                      RtAudioStreamStatus /*status*/, void* self) {
    static_cast<RtOutput*>(self)->pull(static_cast<int16_t*>(out), frames);
    return 0;
  }

  // Opens the default device; false (with the reason) where it cannot.
  bool start(int rate, std::string& why) {
    try {
      if (dac_.getDeviceCount() == 0) {
        why = "no audio output device";
        return false;
      }
      RtAudio::StreamParameters p;
      p.deviceId = dac_.getDefaultOutputDevice();
      p.nChannels = 1;
      unsigned frames = 256;
      // A small device buffer: the latency from a reply to its first sound is mostly the buffer.
      RtAudio::StreamOptions options;
      options.flags = RTAUDIO_MINIMIZE_LATENCY;
      options.numberOfBuffers = 2;
      dac_.openStream(&p, nullptr, RTAUDIO_SINT16, static_cast<unsigned>(rate), &frames,
                      &RtOutput::callback, this, &options);
      margin_ = frames;
      sample_rate_ = static_cast<int>(dac_.getStreamSampleRate());
      null_ = false;
      dac_.startStream();
      // The server takes a first burst of frames to fill its buffer, and they are heard only
      // later; PulseAudio reports no latency, so the burst is the latency's measure.
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
      while (consumed_.load() == 0 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      latency_.store(std::max<int64_t>(dac_.getStreamLatency(), consumed_.load()),
                     std::memory_order_relaxed);
      device_ = dac_.getDeviceInfo(p.deviceId).name;
      return true;
    } catch (const RtAudioError& e) {
      why = e.getMessage();
      return false;
    }
  }
  ~RtOutput() override {
    try {
      if (dac_.isStreamRunning()) dac_.stopStream();
      if (dac_.isStreamOpen()) dac_.closeStream();
    } catch (const RtAudioError&) {
    }
  }
  const std::string& device() const { return device_; }

 private:
  RtAudio dac_;
  std::string device_;
};

// Whether a sound card or a sound server is there to try: without one RtAudio's backends only
// print their failures.
bool soundPossible() {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev/snd", ec)) {
    if (e.path().filename().string().rfind("pcm", 0) == 0) return true;
  }
  if (std::getenv("PULSE_SERVER") != nullptr) return true;
  const char* runtime = std::getenv("XDG_RUNTIME_DIR");
  const std::string dir = runtime != nullptr ? runtime : "/run/user/" + std::to_string(getuid());
  return std::filesystem::exists(dir + "/pulse/native", ec) ||
         std::filesystem::exists(dir + "/pipewire-0", ec);
}

}  // namespace

std::unique_ptr<Output> Output::open(int sample_rate, std::string& notice, bool null_sink) {
  if (!null_sink) {
    std::string why = "no sound card or sound server";
    if (soundPossible()) {
      auto rt = std::make_unique<RtOutput>();
      if (rt->start(sample_rate, why)) {
        notice = "audio: " + rt->device();
        return rt;
      }
    }
    notice = "audio: " + why + "; playing into a silent null sink at real-time pace";
  } else {
    notice = "audio: a silent null sink at real-time pace";
  }
  return std::make_unique<NullOutput>(sample_rate);
}

}  // namespace toon::audio
