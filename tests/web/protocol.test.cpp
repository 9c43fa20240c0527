// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/web/protocol.h"

#include <doctest/doctest.h>

#include <random>

namespace toon::web {
namespace {

using Values = std::array<int32_t, fap::kFapCount>;

std::span<const uint8_t> view(const std::vector<uint8_t>& v) {
  return {v.data(), v.size()};
}

}  // namespace

TEST_CASE("web protocol: FAP frames decode to what was encoded, the mask naming only changes") {
  std::mt19937 random(7);
  std::vector<Values> frames(40);
  Values at{};
  for (Values& f : frames) {
    for (size_t i = 2; i < fap::kFapCount; ++i)
      if (random() % 4 == 0) at[i] = static_cast<int32_t>(random() % 2001) - 1000;
    f = at;
  }
  frames[5] = frames[4];  // a frame that changes nothing
  std::vector<uint8_t> bytes;
  Values sent{};
  appendFaps(bytes, 3, 17, frames, sent);
  CHECK(sent == frames.back());
  Values got{};
  std::string error;
  const std::optional<Decoded> d = decode(view(bytes), got, error);
  REQUIRE_MESSAGE(d, error);
  CHECK(d->kind == Kind::faps);
  CHECK(d->turn == 3);
  CHECK(d->first == 17);
  REQUIRE(d->frames.size() == frames.size());
  for (size_t k = 0; k < frames.size(); ++k) {
    CHECK(d->frames[k] == frames[k]);
    for (size_t i = 0; i < fap::kFapCount; ++i)
      CHECK(d->masks[k].test(i) == (frames[k][i] != (k == 0 ? 0 : frames[k - 1][i])));
  }
  CHECK(d->masks[5].none());
}

TEST_CASE("web protocol: a still face costs its mask alone, values are MPEG-4 quantiser steps") {
  fap::Frame f;
  fap::setValue(f, fap::Fap::open_jaw, 403);  // step 4: 101 steps, 404 back
  const Values q = quantised(f);
  CHECK(q[fap::fapIndex(fap::Fap::open_jaw)] == 101);
  CHECK(dequantised(q)[fap::fapIndex(fap::Fap::open_jaw)] == 404);
  std::vector<uint8_t> bytes;
  Values sent = q;
  const std::vector<Values> same(10, q);
  appendFaps(bytes, 1, 0, same, sent);
  CHECK(bytes.size() == kHeaderBytes + 10 * kMaskBytes);
}

TEST_CASE("web protocol: audio chunks decode to their samples") {
  const std::vector<int16_t> pcm = {0, 1, -1, 32767, -32768, 1234};
  std::vector<uint8_t> bytes;
  appendAudio(bytes, 9, 22050, pcm);
  Values previous{};
  std::string error;
  const std::optional<Decoded> d = decode(view(bytes), previous, error);
  REQUIRE_MESSAGE(d, error);
  CHECK(d->kind == Kind::audio);
  CHECK(d->turn == 9);
  CHECK(d->first == 22050);
  CHECK(d->pcm == pcm);
}

TEST_CASE("web protocol: malformed binary messages are refused with what and where") {
  std::vector<uint8_t> good;
  Values sent{};
  Values one{};
  one[5] = 3;
  appendFaps(good, 1, 0, std::vector<Values>{one}, sent);
  const auto refused = [](std::vector<uint8_t> bytes, const char* words) {
    Values previous{};
    std::string error;
    CHECK_FALSE(decode(view(bytes), previous, error));
    CHECK_MESSAGE(error.find(words) != std::string::npos, error);
    CHECK(error.find("(byte ") != std::string::npos);
  };
  refused({2, 1, 0}, "shorter than its 8-byte header");
  refused({7, 0, 0, 0, 0, 0, 0, 0}, "unknown message kind 7");
  refused({1, 0, 0, 0, 0, 0, 0, 0, 5}, "odd number of bytes");
  refused({2, 0, 0, 0, 0, 0, 0, 0}, "no frames");
  std::vector<uint8_t> cut = good;
  cut.pop_back();
  refused(cut, "cut off");
  std::vector<uint8_t> more = good;
  more.push_back(0);
  refused(more, "bytes after the last FAP frame");
  std::vector<uint8_t> two = good;
  two[1] = 2;
  refused(two, "mask runs past");
  std::vector<uint8_t> high = good;
  high[kHeaderBytes] |= 1;  // FAP 1
  refused(high, "not one of 3..68");
  std::vector<uint8_t> far = good;
  far[kHeaderBytes + kMaskBytes - 1] = 0x80;  // bit 71: FAP 72
  refused(far, "not one of 3..68");
  // A varint past 5 bytes, and a value beyond the FAP's limit.
  std::vector<uint8_t> runs(good.begin(), good.begin() + kHeaderBytes + kMaskBytes);
  runs.insert(runs.end(), {0xff, 0xff, 0xff, 0xff, 0xff, 0x01});
  refused(runs, "cut off or out of its range");
  std::vector<uint8_t> big(good.begin(), good.begin() + kHeaderBytes + kMaskBytes);
  big.insert(big.end(), {0xfe, 0xff, 0xff, 0xff, 0x0f});
  refused(big, "out of its range");
}

TEST_CASE("web protocol: the page's line is text, valid UTF-8, within its length, not empty") {
  std::string error;
  CHECK(acceptedLine(1, "  hello there \r\n", 500, error) == "hello there");
  CHECK(acceptedLine(1, "héllo ☺", 500, error) == "héllo ☺");
  const auto refused = [](int opcode, std::string_view payload, const char* words) {
    std::string why;
    CHECK_FALSE(acceptedLine(opcode, payload, 10, why));
    CHECK_MESSAGE(why.find(words) != std::string::npos, why);
  };
  refused(2, "hello", "binary messages are not accepted");
  refused(0, "hello", "fragmented");
  refused(1, "hello world!", "12 bytes; at most 10");
  refused(1, "a\xff", "not valid UTF-8 (byte 1)");
  refused(1, "\xed\xa0\x80", "not valid UTF-8 (byte 0)");  // a surrogate
  refused(1, " \t\r\n", "empty line");
  refused(1, "", "empty line");
}

TEST_CASE("web protocol: error and notice messages are JSON with the text escaped") {
  CHECK(errorMessage("a \"quoted\"\nline") ==
        "{\"type\":\"error\",\"message\":\"a \\\"quoted\\\"\\nline\"}");
  CHECK(noticeMessage("x") == "{\"type\":\"notice\",\"message\":\"x\"}");
}

}  // namespace toon::web
