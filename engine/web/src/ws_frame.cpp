// SPDX-License-Identifier: GPL-3.0-or-later
#include "ws_frame.h"

#include <algorithm>

#include "toon/base/utf8.h"

namespace toon::web {
namespace {

constexpr size_t kMaxControlBytes = 125;

bool isControl(int opcode) {
  return (opcode & 0x8) != 0;
}

bool isKnown(int opcode) {
  return opcode == kWsContinuation || opcode == kWsText || opcode == kWsBinary ||
         opcode == kWsClose || opcode == kWsPing || opcode == kWsPong;
}

// The codes a peer may send in a close frame (RFC 6455 7.4: 1004–1006 and 1015 are never sent).
bool validCloseCode(unsigned code) {
  if (code >= 3000 && code <= 4999) return true;
  return code >= 1000 && code <= 1014 && code != 1004 && code != 1005 && code != 1006;
}

}  // namespace

WsDecoder::WsDecoder(size_t message_bytes) : message_bytes_(message_bytes) {}

void WsDecoder::fail(std::vector<WsEvent>& events, uint16_t code, const std::string& why) {
  failed_ = true;
  WsEvent e;
  e.type = WsEvent::Type::error;
  e.code = code;
  e.payload = "frame at byte " + std::to_string(frame_start_) + ": " + why;
  events.push_back(std::move(e));
}

bool WsDecoder::feed(std::span<const uint8_t> bytes, std::vector<WsEvent>& events) {
  size_t i = 0;
  while (i < bytes.size() && !failed_) {
    if (!in_payload_) {
      if (head_have_ == 0) frame_start_ = offset_;
      head_[head_have_++] = bytes[i++];
      ++offset_;
      if (head_have_ == 2) {
        // Everything the first two bytes say is checked before more is read.
        const uint8_t b0 = head_[0];
        const uint8_t b1 = head_[1];
        fin_ = (b0 & 0x80) != 0;
        opcode_ = b0 & 0x0f;
        const unsigned len7 = b1 & 0x7f;
        if ((b0 & 0x70) != 0) {
          fail(events, kWsProtocolError, "reserved bits set (no extension was agreed)");
        } else if (!isKnown(opcode_)) {
          fail(events, kWsProtocolError, "reserved opcode " + std::to_string(opcode_));
        } else if ((b1 & 0x80) == 0) {
          fail(events, kWsProtocolError, "an unmasked frame (a client masks every frame)");
        } else if (isControl(opcode_) && !fin_) {
          fail(events, kWsProtocolError, "a fragmented control frame");
        } else if (isControl(opcode_) && len7 > kMaxControlBytes) {
          fail(events, kWsProtocolError, "a control frame of more than 125 bytes");
        } else if (opcode_ == kWsContinuation && message_opcode_ == 0) {
          fail(events, kWsProtocolError, "a continuation frame with no message started");
        } else if ((opcode_ == kWsText || opcode_ == kWsBinary) && message_opcode_ != 0) {
          fail(events, kWsProtocolError, "a new message inside a fragmented one");
        }
        head_need_ = 2 + (len7 == 126 ? 2 : len7 == 127 ? 8 : 0) + 4;
      }
      if (!failed_ && head_have_ >= 2 && head_have_ == head_need_) headerDone(events);
      continue;
    }
    const size_t take = static_cast<size_t>(std::min<uint64_t>(bytes.size() - i, length_ - got_));
    std::string& into = isControl(opcode_) ? control_ : message_;
    for (size_t k = 0; k < take; ++k)
      into.push_back(static_cast<char>(bytes[i + k] ^ mask_[(got_ + k) & 3]));
    got_ += take;
    i += take;
    offset_ += take;
    if (got_ == length_) frameDone(events);
  }
  return !failed_;
}

void WsDecoder::headerDone(std::vector<WsEvent>& events) {
  const unsigned len7 = head_[1] & 0x7f;
  size_t at = 2;
  if (len7 == 126) {
    length_ = (uint64_t{head_[2]} << 8) | head_[3];
    at = 4;
  } else if (len7 == 127) {
    length_ = 0;
    for (size_t k = 0; k < 8; ++k)
      length_ = (length_ << 8) | head_[2 + k];
    at = 10;
    if ((length_ >> 63) != 0) {
      fail(events, kWsProtocolError, "a 64-bit length with its top bit set");
      return;
    }
  } else {
    length_ = len7;
  }
  std::copy_n(head_.begin() + static_cast<std::ptrdiff_t>(at), 4, mask_.begin());
  if (!isControl(opcode_) && length_ > message_bytes_ - std::min(message_bytes_, message_.size())) {
    fail(events, kWsTooBig,
         "a frame of " + std::to_string(length_) + " bytes" +
             (message_.empty()
                  ? std::string()
                  : " after " + std::to_string(message_.size()) + " bytes of its message") +
             ": a message holds at most " + std::to_string(message_bytes_));
    return;
  }
  if (opcode_ == kWsText || opcode_ == kWsBinary) message_opcode_ = opcode_;
  got_ = 0;
  control_.clear();
  if (length_ == 0) {
    frameDone(events);
    return;
  }
  if (!isControl(opcode_)) message_.reserve(message_.size() + static_cast<size_t>(length_));
  in_payload_ = true;
}

void WsDecoder::frameDone(std::vector<WsEvent>& events) {
  in_payload_ = false;
  head_have_ = 0;
  head_need_ = 2;
  WsEvent e;
  if (opcode_ == kWsPing || opcode_ == kWsPong) {
    e.type = opcode_ == kWsPing ? WsEvent::Type::ping : WsEvent::Type::pong;
    e.opcode = opcode_;
    e.payload = std::move(control_);
    control_.clear();
    events.push_back(std::move(e));
    return;
  }
  if (opcode_ == kWsClose) {
    if (control_.size() == 1) {
      fail(events, kWsProtocolError, "a close frame of 1 byte (a code takes 2)");
      return;
    }
    e.type = WsEvent::Type::close;
    e.opcode = kWsClose;
    e.code = kWsNoStatus;
    if (control_.size() >= 2) {
      const unsigned code = (static_cast<unsigned>(static_cast<uint8_t>(control_[0])) << 8) |
                            static_cast<uint8_t>(control_[1]);
      if (!validCloseCode(code)) {
        fail(events, kWsProtocolError, "close code " + std::to_string(code) + " may not be sent");
        return;
      }
      e.code = static_cast<uint16_t>(code);
      e.payload = control_.substr(2);
    }
    control_.clear();
    events.push_back(std::move(e));
    failed_ = true;  // nothing after a close frame is read (RFC 6455 5.5.1)
    return;
  }
  if (!fin_) return;  // more fragments to come
  e.type = WsEvent::Type::message;
  e.opcode = message_opcode_;
  e.payload = std::move(message_);
  message_.clear();
  message_opcode_ = 0;
  events.push_back(std::move(e));
}

void appendWsFrame(std::string& out, int opcode, std::span<const uint8_t> payload) {
  out.push_back(static_cast<char>(0x80 | (opcode & 0x0f)));
  const uint64_t n = payload.size();
  if (n < 126) {
    out.push_back(static_cast<char>(n));
  } else if (n < 65536) {
    out.push_back(static_cast<char>(126));
    out.push_back(static_cast<char>(n >> 8));
    out.push_back(static_cast<char>(n & 0xff));
  } else {
    out.push_back(static_cast<char>(127));
    for (int shift = 56; shift >= 0; shift -= 8)
      out.push_back(static_cast<char>((n >> shift) & 0xff));
  }
  out.append(reinterpret_cast<const char*>(payload.data()), payload.size());
}

std::string wsClosePayload(uint16_t code, std::string_view why) {
  std::string out;
  out.push_back(static_cast<char>(code >> 8));
  out.push_back(static_cast<char>(code & 0xff));
  out += base::utf8::cut(why, kMaxControlBytes - 2);
  return out;
}

std::string wsClientFrame(int opcode, std::string_view payload, std::array<uint8_t, 4> mask,
                          bool fin) {
  std::string out;
  out.push_back(static_cast<char>((fin ? 0x80 : 0) | (opcode & 0x0f)));
  const uint64_t n = payload.size();
  if (n < 126) {
    out.push_back(static_cast<char>(0x80 | n));
  } else if (n < 65536) {
    out.push_back(static_cast<char>(0x80 | 126));
    out.push_back(static_cast<char>(n >> 8));
    out.push_back(static_cast<char>(n & 0xff));
  } else {
    out.push_back(static_cast<char>(0x80 | 127));
    for (int shift = 56; shift >= 0; shift -= 8)
      out.push_back(static_cast<char>((n >> shift) & 0xff));
  }
  for (uint8_t m : mask)
    out.push_back(static_cast<char>(m));
  for (size_t k = 0; k < payload.size(); ++k)
    out.push_back(static_cast<char>(static_cast<uint8_t>(payload[k]) ^ mask[k & 3]));
  return out;
}

}  // namespace toon::web
