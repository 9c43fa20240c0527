// WebSocket frames (RFC 6455) as the server meets them: an incremental decoder of what a client
// sends (masked frames only, every length refused at its header when it is over the cap, before
// a payload byte is kept) and the encoder of what the server sends (unmasked). Pure: no sockets,
// no clocks; the transport, its tests and the fuzz target use it alike.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace toon::web {

// The opcodes of RFC 6455 section 5.2.
enum WsOpcode : int {
  kWsContinuation = 0x0,
  kWsText = 0x1,
  kWsBinary = 0x2,
  kWsClose = 0x8,
  kWsPing = 0x9,
  kWsPong = 0xa,
};

// The close codes the server sends (RFC 6455 section 7.4.1).
enum WsCloseCode : uint16_t {
  kWsNormal = 1000,         // done
  kWsGoingAway = 1001,      // the server stops
  kWsProtocolError = 1002,  // a frame the RFC forbids
  kWsNoStatus = 1005,       // a close frame without a code (never sent)
  kWsPolicy = 1008,         // the server's rules
  kWsTooBig = 1009,         // a message over the cap
  kWsTryLater = 1013,       // the server is full
};

// One thing the decoder found in the stream.
struct WsEvent {
  enum class Type {
    message,  // a whole text or binary message (`opcode`, `payload`)
    ping,     // `payload`: what the pong must carry back
    pong,
    close,  // the peer closes: `code` (kWsNoStatus where it gave none), `payload` its reason
    error,  // the stream broke a rule: `code` is the close code to send, `payload` what is
            // wrong ("frame at byte N: ..."); the decoder reads nothing more
  };
  Type type = Type::message;
  int opcode = kWsText;
  uint16_t code = 0;
  std::string payload;
};

// Decodes a client's byte stream into WsEvents, whatever the chunks it arrives in. Holds at most
// one frame header (14 bytes), one control frame (125 bytes) and one message being assembled (at
// most `message_bytes`): a length over the cap is refused from the header alone.
class WsDecoder {
 public:
  // `message_bytes`: the largest message (all its fragments together) accepted, in bytes.
  explicit WsDecoder(size_t message_bytes);

  // Consumes `bytes`, appending what it completes to `events`. The stream ends at an error (the
  // last event; its close code tells the peer why) or at the peer's close frame: what follows is
  // ignored. Returns false once the stream has ended.
  bool feed(std::span<const uint8_t> bytes, std::vector<WsEvent>& events);

  // Whether the stream has ended (an error or the peer's close).
  bool ended() const { return failed_; }
  // Bytes consumed so far (offsets in errors count from the first byte after the handshake).
  uint64_t offset() const { return offset_; }

 private:
  void headerDone(std::vector<WsEvent>& events);
  void frameDone(std::vector<WsEvent>& events);
  void fail(std::vector<WsEvent>& events, uint16_t code, const std::string& why);

  size_t message_bytes_;
  bool failed_ = false;       // the stream has ended
  uint64_t offset_ = 0;       // stream bytes consumed
  uint64_t frame_start_ = 0;  // offset of the current frame's first byte
  std::array<uint8_t, 14> head_{};
  size_t head_have_ = 0;  // bytes of head_ read
  size_t head_need_ = 2;  // bytes head_ needs, known once its second byte is in
  bool in_payload_ = false;
  bool fin_ = false;
  int opcode_ = 0;
  std::array<uint8_t, 4> mask_{};
  uint64_t length_ = 0;     // the current frame's payload length
  uint64_t got_ = 0;        // of it, read
  std::string control_;     // a control frame's payload
  std::string message_;     // the data message being assembled
  int message_opcode_ = 0;  // its opcode; 0: none started
};

// One unmasked frame, as a server sends it: FIN set, `opcode`, the shortest length encoding.
void appendWsFrame(std::string& out, int opcode, std::span<const uint8_t> payload);

// A close frame's payload: the code (big-endian) and `why` cut to 123 bytes at a UTF-8 boundary.
std::string wsClosePayload(uint16_t code, std::string_view why);

// One masked frame, as a client sends it (for the tests and tools): `mask` is the masking key;
// `fin` clear starts or continues a fragmented message.
std::string wsClientFrame(int opcode, std::string_view payload, std::array<uint8_t, 4> mask,
                          bool fin = true);

}  // namespace toon::web
