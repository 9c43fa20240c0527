// The streaming protocol of `toonface serve` (docs/web.md): the page sends a line as a text
// WebSocket message; the server answers with JSON text messages (hello, reply, notice, end, error)
// and binary messages (audio chunks, FAP frames). Pure functions over bytes, shared by the server,
// its tests, the load test and the fuzz target.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "toon/fap/frame.h"

namespace toon::web {

constexpr int kProtocolVersion = 1;

// The first byte of a binary message.
enum class Kind : uint8_t {
  audio = 1,  // PCM chunk: kind, 0, turn u16, first sample u32, then s16le mono samples
  faps = 2,   // FAP frames: kind, count u8, turn u16, first frame u32, then `count` frames
};

constexpr size_t kHeaderBytes = 8;  // both kinds' header
constexpr size_t kMaskBytes = 9;    // 68 bits: bit i of byte i / 8 is FAP i + 1
constexpr size_t kMaxFramesPerMessage = 255;

// A FAP's value in quantiser steps of the MPEG-4 reference coder (fap::FapInfo::quant_step):
// round(value / step). 68 values; the high-level FAPs 1 and 2 are always 0.
std::array<int32_t, fap::kFapCount> quantised(const fap::Frame& frame);

// The values back in FAPU: q × step.
std::array<int32_t, fap::kFapCount> dequantised(const std::array<int32_t, fap::kFapCount>& q);

// Appends one audio message: `first_sample` counts from the turn's first sample.
void appendAudio(std::vector<uint8_t>& out, uint16_t turn, uint32_t first_sample,
                 std::span<const int16_t> pcm);

// Appends one FAP message of `frames` (1..255 quantised frames, consecutive from `first_frame`:
// frame k shows the face at k / fps seconds on the turn's audio timeline). Each frame holds a mask
// of the FAPs whose quantised value differs from `previous` (the turn's last frame sent; zeros
// before its first), then each such FAP's difference as a zigzag varint; `previous` becomes the
// last frame.
void appendFaps(std::vector<uint8_t>& out, uint16_t turn, uint32_t first_frame,
                std::span<const std::array<int32_t, fap::kFapCount>> frames,
                std::array<int32_t, fap::kFapCount>& previous);

// A decoded binary message (what the page does, in C++ for the tests and the load test).
struct Decoded {
  Kind kind = Kind::audio;
  uint16_t turn = 0;
  uint32_t first = 0;                                       // first sample or first frame
  std::vector<int16_t> pcm;                                 // audio
  std::vector<std::array<int32_t, fap::kFapCount>> frames;  // faps: quantised values
  std::vector<std::bitset<fap::kFapCount>> masks;           // faps: what each frame changed
};

// Decodes a binary message; FAP frames apply to `previous` (updated). Fails with what is wrong
// and the byte offset where it is.
std::optional<Decoded> decode(std::span<const uint8_t> message,
                              std::array<int32_t, fap::kFapCount>& previous, std::string& error);

// What the server accepts from the page: one line of text (a text message, valid UTF-8, 1 to
// `max_bytes` bytes once trimmed). Returns the line, or nullopt with `error` set to the reason
// sent back.
std::optional<std::string> acceptedLine(int opcode, std::string_view payload, size_t max_bytes,
                                        std::string& error);

// The text messages, one JSON object each.
std::string errorMessage(std::string_view message);
std::string noticeMessage(std::string_view message);

}  // namespace toon::web
