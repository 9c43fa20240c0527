// SPDX-License-Identifier: GPL-3.0-or-later
#include "ws_frame.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

namespace toon::web {
namespace {

constexpr std::array<uint8_t, 4> kMask = {0x12, 0x34, 0x56, 0x78};

std::span<const uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

std::vector<WsEvent> decodeAll(const std::string& stream, size_t cap = 4096) {
  WsDecoder d(cap);
  std::vector<WsEvent> events;
  d.feed(bytesOf(stream), events);
  return events;
}

std::vector<WsEvent> decodeByteByByte(const std::string& stream, size_t cap = 4096) {
  WsDecoder d(cap);
  std::vector<WsEvent> events;
  for (char c : stream) {
    const std::string one(1, c);
    d.feed(bytesOf(one), events);
  }
  return events;
}

// A frame header by hand: b0, then the masked length as given (7-bit, 16-bit or 64-bit), then a
// mask; no payload.
std::string header(uint8_t b0, uint64_t length, bool masked = true, int form = 0) {
  std::string out(1, static_cast<char>(b0));
  const uint8_t m = masked ? 0x80 : 0;
  if (form == 0) form = length < 126 ? 7 : length < 65536 ? 16 : 64;
  if (form == 7) {
    out += static_cast<char>(m | length);
  } else if (form == 16) {
    out += static_cast<char>(m | 126);
    out += static_cast<char>(length >> 8);
    out += static_cast<char>(length & 0xff);
  } else {
    out += static_cast<char>(m | 127);
    for (int shift = 56; shift >= 0; shift -= 8)
      out += static_cast<char>((length >> shift) & 0xff);
  }
  if (masked) out += std::string(4, '\x01');
  return out;
}

// The stream's one error: its close code and what it says.
void checkRefused(const std::string& stream, uint16_t code, const std::string& says,
                  size_t cap = 4096) {
  const std::vector<WsEvent> events = decodeAll(stream, cap);
  REQUIRE(!events.empty());
  CHECK(events.back().type == WsEvent::Type::error);
  CHECK(events.back().code == code);
  CHECK_MESSAGE(events.back().payload.find(says) != std::string::npos, events.back().payload);
  // Fed a byte at a time, the same error, and nothing after it.
  const std::vector<WsEvent> slow = decodeByteByByte(stream + std::string(100, 'x'), cap);
  REQUIRE(!slow.empty());
  CHECK(slow.back().type == WsEvent::Type::error);
  CHECK(slow.back().payload == events.back().payload);
}

}  // namespace

TEST_CASE("ws_frame: a masked text message decodes, whole or a byte at a time") {
  const std::string stream = wsClientFrame(kWsText, "hello", kMask) +
                             wsClientFrame(kWsBinary, std::string(300, 'b'), kMask) +
                             wsClientFrame(kWsText, std::string(70000, 'c'), kMask);
  for (const auto& events : {decodeAll(stream, 100000), decodeByteByByte(stream, 100000)}) {
    REQUIRE(events.size() == 3);
    CHECK(events[0].type == WsEvent::Type::message);
    CHECK(events[0].opcode == kWsText);
    CHECK(events[0].payload == "hello");
    CHECK(events[1].opcode == kWsBinary);
    CHECK(events[1].payload == std::string(300, 'b'));
    CHECK(events[2].payload == std::string(70000, 'c'));
  }
}

TEST_CASE("ws_frame: a fragmented message is assembled, a ping between its fragments answered") {
  const std::string stream = wsClientFrame(kWsText, "one ", kMask, false) +
                             wsClientFrame(kWsPing, "p", kMask) +
                             wsClientFrame(kWsContinuation, "two ", kMask, false) +
                             wsClientFrame(kWsContinuation, "three", kMask, true);
  const std::vector<WsEvent> events = decodeByteByByte(stream);
  REQUIRE(events.size() == 2);
  CHECK(events[0].type == WsEvent::Type::ping);
  CHECK(events[0].payload == "p");
  CHECK(events[1].type == WsEvent::Type::message);
  CHECK(events[1].payload == "one two three");
}

TEST_CASE("ws_frame: ping, pong and close are control events, nothing after a close is read") {
  const std::string stream = wsClientFrame(kWsPing, "", kMask) +
                             wsClientFrame(kWsPong, "x", kMask) +
                             wsClientFrame(kWsClose, wsClosePayload(1001, "bye"), kMask) +
                             wsClientFrame(kWsText, "after", kMask);
  WsDecoder d(4096);
  std::vector<WsEvent> events;
  CHECK(!d.feed(bytesOf(stream), events));
  CHECK(d.ended());
  REQUIRE(events.size() == 3);
  CHECK(events[0].type == WsEvent::Type::ping);
  CHECK(events[1].type == WsEvent::Type::pong);
  CHECK(events[2].type == WsEvent::Type::close);
  CHECK(events[2].code == 1001);
  CHECK(events[2].payload == "bye");
  const std::vector<WsEvent> bare = decodeAll(wsClientFrame(kWsClose, "", kMask));
  REQUIRE(bare.size() == 1);
  CHECK(bare[0].code == kWsNoStatus);
}

TEST_CASE("ws_frame: a length over the cap is refused from the header, before any payload") {
  // ~2 GiB claimed, not one payload byte sent: the header alone is refused (1009).
  checkRefused(header(0x81, 2147483648ull), kWsTooBig, "a frame of 2147483648 bytes");
  checkRefused(header(0x82, 4097), kWsTooBig, "a message holds at most 4096");
  checkRefused(header(0x81, 120), kWsTooBig, "a frame of 120 bytes", 100);
  // A lying length in the 16-bit and 64-bit forms alike.
  checkRefused(header(0x81, 65535, true, 16), kWsTooBig, "65535");
  checkRefused(header(0x81, 5000, true, 64), kWsTooBig, "5000");
  // Exactly the cap is accepted.
  const std::vector<WsEvent> at_cap =
      decodeAll(wsClientFrame(kWsText, std::string(4096, 'a'), kMask));
  REQUIRE(at_cap.size() == 1);
  CHECK(at_cap[0].type == WsEvent::Type::message);
}

TEST_CASE("ws_frame: a 64-bit length with its top bit set is refused") {
  checkRefused(header(0x81, 0x8000000000000005ull, true, 64), kWsProtocolError, "top bit");
}

TEST_CASE("ws_frame: a message assembled over the cap is refused at the fragment that passes it") {
  const std::string stream = wsClientFrame(kWsText, std::string(3000, 'a'), kMask, false) +
                             wsClientFrame(kWsContinuation, std::string(3000, 'a'), kMask);
  checkRefused(stream, kWsTooBig, "a frame of 3000 bytes after 3000 bytes of its message");
  checkRefused(stream, kWsTooBig, "frame at byte 3008");
}

TEST_CASE("ws_frame: an unmasked client frame is refused (1002)") {
  checkRefused(header(0x81, 5, false), kWsProtocolError, "an unmasked frame");
}

TEST_CASE("ws_frame: reserved bits and opcodes are refused (1002)") {
  checkRefused(header(0xc1, 1), kWsProtocolError, "reserved bits set");
  checkRefused(header(0x91, 1), kWsProtocolError, "reserved bits set");
  checkRefused(header(0x83, 1), kWsProtocolError, "reserved opcode 3");
  checkRefused(header(0x8b, 1), kWsProtocolError, "reserved opcode 11");
}

TEST_CASE("ws_frame: a control frame over 125 bytes or fragmented is refused (1002)") {
  checkRefused(header(0x89, 126), kWsProtocolError, "a control frame of more than 125 bytes");
  checkRefused(header(0x88, 300), kWsProtocolError, "a control frame of more than 125 bytes");
  checkRefused(header(0x09, 1), kWsProtocolError, "a fragmented control frame");
}

TEST_CASE("ws_frame: a continuation without a start, or a new message inside one, is refused") {
  checkRefused(wsClientFrame(kWsContinuation, "x", kMask), kWsProtocolError,
               "a continuation frame with no message started");
  checkRefused(wsClientFrame(kWsText, "a", kMask, false) + wsClientFrame(kWsText, "b", kMask),
               kWsProtocolError, "a new message inside a fragmented one");
  checkRefused(wsClientFrame(kWsText, "a", kMask, false) + wsClientFrame(kWsBinary, "b", kMask),
               kWsProtocolError, "frame at byte 7:");
}

TEST_CASE("ws_frame: a close frame of 1 byte or with a code that may not be sent is refused") {
  checkRefused(wsClientFrame(kWsClose, "x", kMask), kWsProtocolError, "a close frame of 1 byte");
  checkRefused(wsClientFrame(kWsClose, wsClosePayload(1005, ""), kMask), kWsProtocolError,
               "close code 1005");
  checkRefused(wsClientFrame(kWsClose, wsClosePayload(999, ""), kMask), kWsProtocolError,
               "close code 999");
}

TEST_CASE("ws_frame: the server's frames are unmasked with the shortest length") {
  for (size_t n : {size_t{0}, size_t{125}, size_t{126}, size_t{65535}, size_t{65536}}) {
    std::string out;
    const std::string payload(n, 'z');
    appendWsFrame(out, kWsBinary, bytesOf(payload));
    const size_t head = n < 126 ? 2 : n < 65536 ? 4 : 10;
    REQUIRE(out.size() == head + n);
    CHECK(static_cast<uint8_t>(out[0]) == 0x82);
    CHECK((static_cast<uint8_t>(out[1]) & 0x80) == 0);
    CHECK((static_cast<uint8_t>(out[1]) & 0x7f) == (n < 126 ? n : n < 65536 ? 126 : 127));
  }
  const std::string why(300, 'w');
  CHECK(wsClosePayload(1000, why).size() == 125);
  // (é is two bytes: a cut never splits it)
  std::string accents;
  for (int k = 0; k < 100; ++k)
    accents += "\xc3\xa9";
  CHECK(wsClosePayload(1000, accents).size() == 124);
}

}  // namespace toon::web
