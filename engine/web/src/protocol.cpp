// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/web/protocol.h"

#include <cmath>

#include "toon/base/json_string.h"
#include "toon/base/utf8.h"

namespace toon::web {
namespace {

void put16(std::vector<uint8_t>& out, uint32_t v) {
  out.push_back(static_cast<uint8_t>(v & 0xff));
  out.push_back(static_cast<uint8_t>((v >> 8) & 0xff));
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}

uint32_t get16(std::span<const uint8_t> m, size_t at) {
  return static_cast<uint32_t>(m[at]) | static_cast<uint32_t>(m[at + 1]) << 8;
}

uint32_t get32(std::span<const uint8_t> m, size_t at) {
  return get16(m, at) | get16(m, at + 2) << 16;
}

void putVarint(std::vector<uint8_t>& out, int32_t v) {
  // zigzag: 0, -1, 1, -2, … → 0, 1, 2, 3, …
  uint32_t z = (static_cast<uint32_t>(v) << 1) ^ static_cast<uint32_t>(v >> 31);
  while (z >= 0x80) {
    out.push_back(static_cast<uint8_t>(z | 0x80));
    z >>= 7;
  }
  out.push_back(static_cast<uint8_t>(z));
}

// A varint at `at` (advanced), or nullopt where it runs off the end or past 5 bytes.
std::optional<int32_t> getVarint(std::span<const uint8_t> m, size_t& at) {
  uint32_t z = 0;
  for (int shift = 0; shift < 35; shift += 7) {
    if (at >= m.size()) return std::nullopt;
    const uint8_t b = m[at++];
    z |= static_cast<uint32_t>(b & 0x7f) << shift;
    if ((b & 0x80) == 0) return static_cast<int32_t>((z >> 1) ^ (~(z & 1) + 1));
  }
  return std::nullopt;
}

std::string at(size_t offset) {
  return " (byte " + std::to_string(offset) + ")";
}

}  // namespace

std::array<int32_t, fap::kFapCount> quantised(const fap::Frame& frame) {
  std::array<int32_t, fap::kFapCount> q{};
  const auto table = fap::fapTable();
  for (size_t i = 2; i < fap::kFapCount; ++i) {
    const double step = std::max<uint16_t>(table[i].quant_step, 1);
    q[i] = static_cast<int32_t>(std::lround(frame.values[i] / step));
  }
  return q;
}

std::array<int32_t, fap::kFapCount> dequantised(const std::array<int32_t, fap::kFapCount>& q) {
  std::array<int32_t, fap::kFapCount> v{};
  const auto table = fap::fapTable();
  for (size_t i = 2; i < fap::kFapCount; ++i)
    v[i] = q[i] * std::max<int32_t>(table[i].quant_step, 1);
  return v;
}

void appendAudio(std::vector<uint8_t>& out, uint16_t turn, uint32_t first_sample,
                 std::span<const int16_t> pcm) {
  out.push_back(static_cast<uint8_t>(Kind::audio));
  out.push_back(0);
  put16(out, turn);
  put32(out, first_sample);
  for (const int16_t s : pcm)
    put16(out, static_cast<uint16_t>(s));
}

void appendFaps(std::vector<uint8_t>& out, uint16_t turn, uint32_t first_frame,
                std::span<const std::array<int32_t, fap::kFapCount>> frames,
                std::array<int32_t, fap::kFapCount>& previous) {
  out.push_back(static_cast<uint8_t>(Kind::faps));
  out.push_back(static_cast<uint8_t>(frames.size()));
  put16(out, turn);
  put32(out, first_frame);
  for (const auto& f : frames) {
    const size_t mask_at = out.size();
    out.resize(out.size() + kMaskBytes, 0);
    for (size_t i = 2; i < fap::kFapCount; ++i) {
      if (f[i] == previous[i]) continue;
      out[mask_at + i / 8] = static_cast<uint8_t>(out[mask_at + i / 8] | (1u << (i % 8)));
      putVarint(out, f[i] - previous[i]);
    }
    previous = f;
  }
}

std::optional<Decoded> decode(std::span<const uint8_t> m,
                              std::array<int32_t, fap::kFapCount>& previous, std::string& error) {
  if (m.size() < kHeaderBytes) {
    error = "a binary message shorter than its 8-byte header" + at(m.size());
    return std::nullopt;
  }
  Decoded d;
  d.turn = static_cast<uint16_t>(get16(m, 2));
  d.first = get32(m, 4);
  if (m[0] == static_cast<uint8_t>(Kind::audio)) {
    d.kind = Kind::audio;
    if (m[1] != 0 || (m.size() - kHeaderBytes) % 2 != 0) {
      error = "an audio message with an odd number of bytes or a non-zero second byte" + at(1);
      return std::nullopt;
    }
    for (size_t i = kHeaderBytes; i < m.size(); i += 2)
      d.pcm.push_back(static_cast<int16_t>(get16(m, i)));
    return d;
  }
  if (m[0] != static_cast<uint8_t>(Kind::faps)) {
    error = "an unknown message kind " + std::to_string(m[0]) + at(0);
    return std::nullopt;
  }
  d.kind = Kind::faps;
  const size_t count = m[1];
  if (count == 0) {
    error = "a FAP message with no frames" + at(1);
    return std::nullopt;
  }
  size_t pos = kHeaderBytes;
  for (size_t k = 0; k < count; ++k) {
    if (pos + kMaskBytes > m.size()) {
      error = "a FAP frame's mask runs past the message" + at(pos);
      return std::nullopt;
    }
    std::bitset<fap::kFapCount> mask;
    for (size_t i = 0; i < kMaskBytes * 8; ++i) {
      if ((m[pos + i / 8] >> (i % 8) & 1u) == 0) continue;
      if (i < 2 || i >= fap::kFapCount) {
        error = "a FAP mask names FAP " + std::to_string(i + 1) + ", not one of 3..68" + at(pos);
        return std::nullopt;
      }
      mask.set(i);
    }
    pos += kMaskBytes;
    for (size_t i = 2; i < fap::kFapCount; ++i) {
      if (!mask.test(i)) continue;
      const size_t start = pos;
      const std::optional<int32_t> delta = getVarint(m, pos);
      const int64_t v = delta ? static_cast<int64_t>(previous[i]) + *delta : 0;
      if (!delta || v > fap::fapInfo(static_cast<fap::Fap>(i + 1)).limit ||
          v < -fap::fapInfo(static_cast<fap::Fap>(i + 1)).limit) {
        error = "a FAP value that is cut off or out of its range" + at(start);
        return std::nullopt;
      }
      previous[i] = static_cast<int32_t>(v);
    }
    d.frames.push_back(previous);
    d.masks.push_back(mask);
  }
  if (pos != m.size()) {
    error = "bytes after the last FAP frame" + at(pos);
    return std::nullopt;
  }
  return d;
}

std::optional<std::string> acceptedLine(int opcode, std::string_view payload, size_t max_bytes,
                                        std::string& error) {
  if (opcode != 1) {
    error = opcode == 2 ? "binary messages are not accepted: send a line as text"
                        : "fragmented messages are not accepted: send a line in one text message";
    return std::nullopt;
  }
  if (payload.size() > max_bytes) {
    error = "the line is " + std::to_string(payload.size()) + " bytes; at most " +
            std::to_string(max_bytes) + " are accepted";
    return std::nullopt;
  }
  for (size_t i = 0; i < payload.size();) {
    const size_t n = base::utf8::length(payload, i);
    if (n == 0) {
      error = "the line is not valid UTF-8 (byte " + std::to_string(i) + ")";
      return std::nullopt;
    }
    i += n;
  }
  size_t b = 0, e = payload.size();
  while (b < e &&
         (payload[b] == ' ' || payload[b] == '\t' || payload[b] == '\n' || payload[b] == '\r'))
    ++b;
  while (e > b && (payload[e - 1] == ' ' || payload[e - 1] == '\t' || payload[e - 1] == '\n' ||
                   payload[e - 1] == '\r'))
    --e;
  if (b == e) {
    error = "an empty line: type something to say";
    return std::nullopt;
  }
  return std::string(payload.substr(b, e - b));
}

std::string errorMessage(std::string_view message) {
  return "{\"type\":\"error\",\"message\":" + base::jsonString(message) + "}";
}

std::string noticeMessage(std::string_view message) {
  return "{\"type\":\"notice\",\"message\":" + base::jsonString(message) + "}";
}

}  // namespace toon::web
