// SPDX-License-Identifier: GPL-3.0-or-later
#include "http_head.h"

#include <algorithm>
#include <cctype>

namespace toon::web {
namespace {

constexpr size_t kMaxMethodBytes = 16;
constexpr std::string_view kWebSocketGuid = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11";
constexpr std::string_view kBase64 =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// RFC 9110 5.6.2: the characters of a token (methods, header names).
bool isTokenChar(unsigned char c) {
  if (std::isalnum(c) != 0) return true;
  return std::string_view("!#$%&'*+-.^_`|~").find(static_cast<char>(c)) != std::string_view::npos;
}

char lower(char c) {
  return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

bool equalsNoCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](char x, char y) { return lower(x) == lower(y); });
}

// Whether a comma-separated header value lists `token` (case-insensitive).
bool listsToken(std::string_view value, std::string_view token) {
  while (!value.empty()) {
    const size_t comma = value.find(',');
    std::string_view item = value.substr(0, comma);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t'))
      item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t'))
      item.remove_suffix(1);
    if (equalsNoCase(item, token)) return true;
    if (comma == std::string_view::npos) break;
    value.remove_prefix(comma + 1);
  }
  return false;
}

uint32_t rotl(uint32_t x, int n) {
  return (x << n) | (x >> (32 - n));
}

HttpAnswer refusal(int status, std::string reason, std::string body) {
  HttpAnswer a;
  a.status = status;
  a.reason = std::move(reason);
  a.body = std::move(body) + "\n";
  return a;
}

}  // namespace

const std::string* HttpRequest::header(std::string_view name) const {
  for (const auto& [n, v] : headers)
    if (n == name) return &v;
  return nullptr;
}

HttpHeadParser::HttpHeadParser(HeadLimits limits) : limits_(limits) {}

void HttpHeadParser::fail(int status, size_t column, const std::string& why) {
  state_ = State::error;
  error_status_ = status;
  error_ = "line " + std::to_string(line_number_ + 1) + ", column " + std::to_string(column) +
           ": " + why;
}

HttpHeadParser::State HttpHeadParser::feed(std::span<const uint8_t> bytes, size_t& consumed) {
  consumed = 0;
  while (consumed < bytes.size() && state_ == State::more) {
    const uint8_t b = bytes[consumed++];
    if (++head_bytes_ > limits_.head_bytes) {
      fail(431, line_.size() + 1,
           "the request head is over " + std::to_string(limits_.head_bytes) + " bytes");
      break;
    }
    if (saw_cr_ && b != '\n') {
      fail(400, line_.size() + 1, "a CR not followed by LF");
      break;
    }
    if (b == '\r') {
      saw_cr_ = true;
      continue;
    }
    if (b == '\n') {
      saw_cr_ = false;
      const std::string text = std::move(line_);
      line_.clear();
      line(text);
      if (state_ == State::more) ++line_number_;
      continue;
    }
    if (line_.size() >= limits_.line_bytes) {
      fail(line_number_ == 0 ? 414 : 431, line_.size() + 1,
           "a line over " + std::to_string(limits_.line_bytes) + " bytes");
      break;
    }
    line_.push_back(static_cast<char>(b));
  }
  return state_;
}

void HttpHeadParser::line(std::string_view text) {
  if (line_number_ == 0) {
    const size_t sp1 = text.find(' ');
    const size_t sp2 = sp1 == std::string_view::npos ? sp1 : text.find(' ', sp1 + 1);
    if (text.empty()) return fail(400, 1, "an empty request line");
    if (sp2 == std::string_view::npos || text.find(' ', sp2 + 1) != std::string_view::npos)
      return fail(400, 1, "a request line is METHOD TARGET HTTP/1.1");
    const std::string_view method = text.substr(0, sp1);
    const std::string_view target = text.substr(sp1 + 1, sp2 - sp1 - 1);
    const std::string_view version = text.substr(sp2 + 1);
    if (method.empty() || method.size() > kMaxMethodBytes ||
        !std::all_of(method.begin(), method.end(),
                     [](char c) { return isTokenChar(static_cast<unsigned char>(c)); }))
      return fail(400, 1, "not a method");
    if (target.empty() || target[0] != '/')
      return fail(400, sp1 + 2, "the target must start with /");
    for (size_t k = 0; k < target.size(); ++k) {
      const auto c = static_cast<unsigned char>(target[k]);
      if (c <= 0x20 || c >= 0x7f)
        return fail(400, sp1 + 2 + k, "a control or non-ASCII byte in the target");
    }
    if (version == "HTTP/1.1" || version == "HTTP/1.0") {
      request_.minor_version = version.back() - '0';
    } else if (version.size() == 8 && version.substr(0, 5) == "HTTP/" &&
               std::isdigit(static_cast<unsigned char>(version[5])) != 0 && version[6] == '.' &&
               std::isdigit(static_cast<unsigned char>(version[7])) != 0) {
      return fail(505, sp2 + 2, "HTTP/1.1 only");
    } else {
      return fail(400, sp2 + 2, "not an HTTP version");
    }
    request_.method = method;
    request_.target = target;
    return;
  }
  if (text.empty()) return finish();
  if (text[0] == ' ' || text[0] == '\t') return fail(400, 1, "a folded header line (obs-fold)");
  if (static_cast<int>(request_.headers.size()) >= limits_.header_count)
    return fail(431, 1, "more than " + std::to_string(limits_.header_count) + " headers");
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos) return fail(400, 1, "a header line without a colon");
  if (colon == 0) return fail(400, 1, "a header without a name");
  for (size_t k = 0; k < colon; ++k) {
    if (!isTokenChar(static_cast<unsigned char>(text[k])))
      return fail(400, k + 1, "not a header name");
  }
  std::string name(text.substr(0, colon));
  std::transform(name.begin(), name.end(), name.begin(), lower);
  size_t first = colon + 1;
  size_t last = text.size();
  while (first < last && (text[first] == ' ' || text[first] == '\t'))
    ++first;
  while (last > first && (text[last - 1] == ' ' || text[last - 1] == '\t'))
    --last;
  for (size_t k = first; k < last; ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if ((c < 0x20 && c != '\t') || c == 0x7f)
      return fail(400, k + 1, "a control character in " + name);
  }
  std::string value(text.substr(first, last - first));
  if (name == "host") {
    if (request_.header("host") != nullptr) return fail(400, 1, "two Host headers");
    request_.host = value;
  } else if (name == "origin") {
    request_.origin = value;
  } else if (name == "sec-websocket-key") {
    request_.ws_key = value;
  } else if (name == "sec-websocket-version") {
    request_.ws_version = value;
  } else if (name == "content-length") {
    if (value.empty() || !std::all_of(value.begin(), value.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c)) != 0;
        }))
      return fail(400, first + 1, "Content-Length is not a number");
    if (value.find_first_not_of('0') != std::string::npos)
      return fail(413, first + 1, "a request body (this server reads none)");
  } else if (name == "transfer-encoding") {
    return fail(501, first + 1, "Transfer-Encoding (this server reads no body)");
  }
  request_.headers.emplace_back(std::move(name), std::move(value));
}

void HttpHeadParser::finish() {
  if (request_.minor_version == 1 && request_.header("host") == nullptr)
    return fail(400, 1, "no Host header (HTTP/1.1 requires one)");
  const std::string* upgrade = request_.header("upgrade");
  const std::string* connection = request_.header("connection");
  request_.upgrade = upgrade != nullptr && connection != nullptr &&
                     listsToken(*upgrade, "websocket") && listsToken(*connection, "upgrade");
  state_ = State::done;
}

std::optional<HttpAnswer> handshakeRefusal(const HttpRequest& request) {
  if (request.method != "GET") return refusal(400, "Bad Request", "a WebSocket opens with GET");
  if (request.minor_version != 1) return refusal(400, "Bad Request", "a WebSocket needs HTTP/1.1");
  const std::optional<std::string> key = unbase64(request.ws_key);
  if (!key || key->size() != 16)
    return refusal(400, "Bad Request", "Sec-WebSocket-Key is not 16 bytes in base64");
  if (request.ws_version != "13") {
    HttpAnswer a = refusal(426, "Upgrade Required", "Sec-WebSocket-Version 13 only");
    a.headers.emplace_back("Sec-WebSocket-Version", "13");
    return a;
  }
  return std::nullopt;
}

std::string websocketAccept(std::string_view key) {
  std::string text(key);
  text += kWebSocketGuid;
  const std::array<uint8_t, 20> digest = sha1(text);
  return base64(digest);
}

std::array<uint8_t, 20> sha1(std::string_view bytes) {
  uint32_t h[5] = {0x67452301u, 0xefcdab89u, 0x98badcfeu, 0x10325476u, 0xc3d2e1f0u};
  const uint64_t bits = uint64_t{bytes.size()} * 8;
  // The message, a 1 bit, zeros to 56 mod 64 bytes, then the length in bits, big-endian.
  const size_t padded = ((bytes.size() + 8) / 64 + 1) * 64;
  std::array<uint8_t, 64> block{};
  for (size_t start = 0; start < padded; start += 64) {
    for (size_t k = 0; k < 64; ++k) {
      const size_t at = start + k;
      if (at < bytes.size()) {
        block[k] = static_cast<uint8_t>(bytes[at]);
      } else if (at == bytes.size()) {
        block[k] = 0x80;
      } else if (at >= padded - 8) {
        block[k] = static_cast<uint8_t>(bits >> (8 * (padded - 1 - at)));
      } else {
        block[k] = 0;
      }
    }
    uint32_t w[80];
    for (int t = 0; t < 16; ++t)
      w[t] = (uint32_t{block[4 * t]} << 24) | (uint32_t{block[4 * t + 1]} << 16) |
             (uint32_t{block[4 * t + 2]} << 8) | block[4 * t + 3];
    for (int t = 16; t < 80; ++t)
      w[t] = rotl(w[t - 3] ^ w[t - 8] ^ w[t - 14] ^ w[t - 16], 1);
    uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4];
    for (int t = 0; t < 80; ++t) {
      uint32_t f = 0, k = 0;
      if (t < 20) {
        f = (b & c) | (~b & d);
        k = 0x5a827999u;
      } else if (t < 40) {
        f = b ^ c ^ d;
        k = 0x6ed9eba1u;
      } else if (t < 60) {
        f = (b & c) | (b & d) | (c & d);
        k = 0x8f1bbcdcu;
      } else {
        f = b ^ c ^ d;
        k = 0xca62c1d6u;
      }
      const uint32_t temp = rotl(a, 5) + f + e + k + w[t];
      e = d;
      d = c;
      c = rotl(b, 30);
      b = a;
      a = temp;
    }
    h[0] += a;
    h[1] += b;
    h[2] += c;
    h[3] += d;
    h[4] += e;
  }
  std::array<uint8_t, 20> out{};
  for (size_t k = 0; k < 20; ++k)
    out[k] = static_cast<uint8_t>(h[k / 4] >> (24 - 8 * (k % 4)));
  return out;
}

std::string base64(std::span<const uint8_t> bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t k = 0; k < bytes.size(); k += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - k);
    uint32_t v = uint32_t{bytes[k]} << 16;
    if (n > 1) v |= uint32_t{bytes[k + 1]} << 8;
    if (n > 2) v |= bytes[k + 2];
    out += kBase64[(v >> 18) & 63];
    out += kBase64[(v >> 12) & 63];
    out += n > 1 ? kBase64[(v >> 6) & 63] : '=';
    out += n > 2 ? kBase64[v & 63] : '=';
  }
  return out;
}

std::optional<std::string> unbase64(std::string_view text) {
  if (text.size() % 4 != 0) return std::nullopt;
  std::string out;
  for (size_t k = 0; k < text.size(); k += 4) {
    uint32_t v = 0;
    int pad = 0;
    for (size_t j = 0; j < 4; ++j) {
      const char c = text[k + j];
      if (c == '=' && k + 4 == text.size() && j >= 2) {
        ++pad;
        v <<= 6;
        continue;
      }
      const size_t at = kBase64.find(c);
      if (at == std::string_view::npos || pad > 0) return std::nullopt;
      v = (v << 6) | static_cast<uint32_t>(at);
    }
    out += static_cast<char>(v >> 16);
    if (pad < 2) out += static_cast<char>((v >> 8) & 0xff);
    if (pad < 1) out += static_cast<char>(v & 0xff);
  }
  return out;
}

std::string answerHead(const HttpAnswer& answer) {
  const auto clean = [](std::string_view s) {
    std::string out;
    for (char c : s)
      if (c != '\r' && c != '\n') out += c;
    return out;
  };
  const size_t length = answer.shared_body ? answer.shared_body->size() : answer.body.size();
  std::string out = "HTTP/1.1 " + std::to_string(answer.status) + " " + clean(answer.reason) +
                    "\r\nContent-Type: " + clean(answer.type) +
                    "\r\nContent-Length: " + std::to_string(length) + "\r\n";
  for (const auto& [name, value] : answer.headers)
    out += clean(name) + ": " + clean(value) + "\r\n";
  out += "Connection: close\r\n\r\n";
  return out;
}

}  // namespace toon::web
