// libFuzzer target for the HTTP request-head parser (engine/web/src/http_head.cpp) and the
// WebSocket handshake. The first byte picks the caps and how the rest is cut into chunks. Never
// crash; the verdict does not depend on the chunks; a refusal names a line and column and a 4xx/5xx
// status; the caps hold; a head that asks for an upgrade gets a refusal or an accept key.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>

#include "http_head.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using toon::web::HttpHeadParser;
  if (size == 0) return 0;
  toon::web::HeadLimits limits;
  limits.head_bytes = 64 + (data[0] & 7) * 256;
  limits.line_bytes = 16 + ((data[0] >> 3) & 3) * 128;
  limits.header_count = 1 + ((data[0] >> 5) & 7) * 4;
  const size_t chunk = 1 + (data[0] % 13);
  const std::span<const uint8_t> stream(data + 1, size - 1);

  HttpHeadParser whole(limits);
  size_t used = 0;
  whole.feed(stream, used);
  HttpHeadParser cut(limits);
  size_t total = 0;
  for (size_t at = 0; at < stream.size() && cut.state() == HttpHeadParser::State::more;
       at += chunk) {
    size_t one = 0;
    cut.feed(stream.subspan(at, std::min(chunk, stream.size() - at)), one);
    total += one;
  }
  if (whole.state() != cut.state() || whole.error() != cut.error()) std::abort();
  if (used > stream.size() || used > limits.head_bytes + 1) std::abort();
  if (whole.state() == HttpHeadParser::State::error) {
    if (whole.error().rfind("line ", 0) != 0 || whole.errorStatus() < 400 ||
        whole.errorStatus() > 505)
      std::abort();
    return 0;
  }
  if (whole.state() != HttpHeadParser::State::done) return 0;
  if (total != used) std::abort();
  const toon::web::HttpRequest& r = whole.request();
  if (static_cast<int>(r.headers.size()) > limits.header_count) std::abort();
  if (r.method != cut.request().method || r.target != cut.request().target) std::abort();
  if (r.upgrade) {
    const auto refused = toon::web::handshakeRefusal(r);
    if (!refused && toon::web::websocketAccept(r.ws_key).size() != 28) std::abort();
  }
  return 0;
}
