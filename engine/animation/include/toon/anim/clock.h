// Clocks: what time the animator samples at. Sampling itself is a pure function of time.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

namespace toon::anim {

class Clock {
 public:
  virtual ~Clock() = default;
  // Seconds since the clock started.
  virtual double now() const = 0;
};

// Time on the steady system clock, from construction (or the last restart).
class WallClock final : public Clock {
 public:
  WallClock() : start_(std::chrono::steady_clock::now()) {}
  double now() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Time as the listener hears it: audio frames the device has consumed, less its reported output
// latency, at the stream's sample rate. Never negative, never backwards.
class AudioClock final : public Clock {
 public:
  // frames_consumed: frames handed to the device so far; latency_frames: the device's latency.
  AudioClock(std::function<int64_t()> frames_consumed, std::function<int64_t()> latency_frames,
             double sample_rate)
      : consumed_(std::move(frames_consumed)),
        latency_(std::move(latency_frames)),
        rate_(sample_rate) {}
  double now() const override {
    const double t = static_cast<double>(consumed_() - latency_()) / rate_;
    if (t > last_) last_ = t;
    return last_;
  }

 private:
  std::function<int64_t()> consumed_, latency_;
  double rate_;
  mutable double last_ = 0.0;
};

}  // namespace toon::anim
