// libFuzzer target for the WebSocket frame decoder (engine/web/src/ws_frame.cpp): what a client
// sends after the handshake. The first byte picks the message cap and how the rest is cut into
// chunks. Never crash; an error is the last event and comes once; no message is over the cap; the
// events do not depend on the chunks; a message encoded again as a client frame decodes the same.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "ws_frame.h"

namespace {

using toon::web::WsDecoder;
using toon::web::WsEvent;

bool same(const std::vector<WsEvent>& a, const std::vector<WsEvent>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k].type != b[k].type || a[k].opcode != b[k].opcode || a[k].code != b[k].code ||
        a[k].payload != b[k].payload)
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const size_t cap = size_t{1} << (data[0] % 16);  // 1 B .. 32 KiB
  const size_t chunk = 1 + (data[0] >> 4);         // 1 .. 16 bytes a feed
  const std::span<const uint8_t> stream(data + 1, size - 1);

  WsDecoder whole(cap);
  std::vector<WsEvent> a;
  whole.feed(stream, a);
  WsDecoder cut(cap);
  std::vector<WsEvent> b;
  for (size_t at = 0; at < stream.size(); at += chunk)
    cut.feed(stream.subspan(at, std::min(chunk, stream.size() - at)), b);
  if (!same(a, b)) std::abort();
  if (whole.offset() > stream.size()) std::abort();

  for (size_t k = 0; k < a.size(); ++k) {
    const WsEvent& e = a[k];
    if (e.type == WsEvent::Type::error) {
      if (k + 1 != a.size() || !whole.ended()) std::abort();
      if (e.code != toon::web::kWsProtocolError && e.code != toon::web::kWsTooBig) std::abort();
      if (e.payload.rfind("frame at byte ", 0) != 0) std::abort();
    }
    if (e.type == WsEvent::Type::close && k + 1 != a.size()) std::abort();
    if (e.type == WsEvent::Type::message) {
      if (e.payload.size() > cap) std::abort();
      if (e.opcode != toon::web::kWsText && e.opcode != toon::web::kWsBinary) std::abort();
      const std::string again = toon::web::wsClientFrame(e.opcode, e.payload, {7, 0, 255, 9});
      WsDecoder d(cap);
      std::vector<WsEvent> back;
      d.feed({reinterpret_cast<const uint8_t*>(again.data()), again.size()}, back);
      if (back.size() != 1 || back[0].payload != e.payload) std::abort();
    }
    if ((e.type == WsEvent::Type::ping || e.type == WsEvent::Type::pong) && e.payload.size() > 125)
      std::abort();
  }
  return 0;
}
