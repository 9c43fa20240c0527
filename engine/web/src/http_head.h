// HTTP/1.1 request heads (RFC 9112) as the server meets them: an incremental parser with caps on
// the head's bytes, its lines and its header count, and the WebSocket opening handshake (RFC 6455
// section 4: Sec-WebSocket-Key → Sec-WebSocket-Accept, with SHA-1 and base64 of our own). Pure:
// no sockets, no clocks.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace toon::web {

// A request head, parsed.
struct HttpRequest {
  std::string method;      // "GET", as sent (methods are case-sensitive)
  std::string target;      // the request target as sent: "/", "/ws", "/a?b"
  std::string host;        // the Host header ("" where there was none)
  std::string origin;      // the Origin header ("" where there was none)
  bool upgrade = false;    // asks for a WebSocket (Upgrade: websocket, Connection: upgrade)
  std::string ws_key;      // Sec-WebSocket-Key, as sent
  std::string ws_version;  // Sec-WebSocket-Version, as sent
  int minor_version = 1;   // HTTP/1.<minor_version>
  // Every header in order, names lower-cased, values with surrounding blanks trimmed.
  std::vector<std::pair<std::string, std::string>> headers;

  // The first header named `name` (lower case), or nullptr.
  const std::string* header(std::string_view name) const;
};

// What the server answers a plain request (or a refused upgrade).
struct HttpAnswer {
  int status = 200;
  std::string reason = "OK";
  std::string type = "text/plain; charset=utf-8";  // Content-Type
  std::string body;
  // Extra headers (Content-Security-Policy, …); Content-Type, Content-Length and Connection are
  // the transport's.
  std::vector<std::pair<std::string, std::string>> headers;
  // Where set, served instead of `body` without a copy (a file held in memory).
  std::shared_ptr<const std::string> shared_body;
};

// Caps on a request head; every one is refused past it, never buffered further.
struct HeadLimits {
  size_t head_bytes = 8192;  // the whole head, request line to the blank line
  size_t line_bytes = 4096;  // one line (the request line or a header), without its CRLF
  int header_count = 64;     // header lines
};

// Parses one request head from a byte stream in any chunks; holds at most `head_bytes`.
class HttpHeadParser {
 public:
  enum class State { more, done, error };

  explicit HttpHeadParser(HeadLimits limits = {});

  // Consumes bytes up to the end of the head (the blank line) and sets `consumed` to how many it
  // took (what follows is not the head's: a WebSocket's first frames). Returns done once the head
  // is complete, error once it is refused (further calls return error), else more.
  State feed(std::span<const uint8_t> bytes, size_t& consumed);

  State state() const { return state_; }
  const HttpRequest& request() const { return request_; }
  // Where refused: the status to answer (400, 414, 431, 501, 505) and what is wrong
  // ("line L, column C: ...").
  int errorStatus() const { return error_status_; }
  const std::string& error() const { return error_; }

 private:
  void line(std::string_view text);
  void fail(int status, size_t column, const std::string& why);
  void finish();

  HeadLimits limits_;
  State state_ = State::more;
  HttpRequest request_;
  std::string line_;  // the line being read (without CR LF)
  bool saw_cr_ = false;
  size_t head_bytes_ = 0;
  int line_number_ = 0;  // lines completed
  int error_status_ = 0;
  std::string error_;
};

// The answer a WebSocket upgrade request gets from the handshake's own rules where they are
// broken (not GET, HTTP/1.0, a Sec-WebSocket-Key that is not 16 bytes in base64, a version other
// than 13), else nullopt.
std::optional<HttpAnswer> handshakeRefusal(const HttpRequest& request);

// Sec-WebSocket-Accept for a Sec-WebSocket-Key: base64(SHA-1(key + the RFC's GUID)).
std::string websocketAccept(std::string_view key);

// The SHA-1 digest (FIPS 180-4) of `bytes`: 20 bytes.
std::array<uint8_t, 20> sha1(std::string_view bytes);

// Standard base64 (RFC 4648 section 4) with padding.
std::string base64(std::span<const uint8_t> bytes);

// The bytes of standard padded base64, or nullopt where `text` is not that.
std::optional<std::string> unbase64(std::string_view text);

// The bytes of an answer's head: status line, Content-Type, Content-Length (the body's size),
// the extra headers, Connection: close, blank line.
std::string answerHead(const HttpAnswer& answer);

}  // namespace toon::web
