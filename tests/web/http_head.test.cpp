// SPDX-License-Identifier: GPL-3.0-or-later
#include "http_head.h"

#include <doctest/doctest.h>

#include <string>

namespace toon::web {
namespace {

std::span<const uint8_t> bytesOf(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

std::string hex(std::span<const uint8_t> bytes) {
  std::string out;
  for (uint8_t b : bytes) {
    const char* digits = "0123456789abcdef";
    out += digits[b >> 4];
    out += digits[b & 15];
  }
  return out;
}

// The parser's verdict on `text` fed whole.
HttpHeadParser parsed(const std::string& text, HeadLimits limits = {}) {
  HttpHeadParser p(limits);
  size_t used = 0;
  p.feed(bytesOf(text), used);
  return p;
}

void checkRefused(const std::string& text, int status, const std::string& says,
                  HeadLimits limits = {}) {
  const HttpHeadParser p = parsed(text, limits);
  CHECK_MESSAGE(p.state() == HttpHeadParser::State::error, text);
  CHECK(p.errorStatus() == status);
  CHECK_MESSAGE(p.error().find(says) != std::string::npos, p.error());
  // A byte at a time: the same.
  HttpHeadParser slow(limits);
  for (char c : text) {
    size_t used = 0;
    const char one[1] = {c};
    if (slow.feed(bytesOf(std::string_view(one, 1)), used) != HttpHeadParser::State::more) break;
  }
  CHECK(slow.state() == HttpHeadParser::State::error);
  CHECK(slow.error() == p.error());
}

constexpr std::string_view kUpgrade =
    "GET /ws HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nUpgrade: WebSocket\r\n"
    "Connection: keep-alive, Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
    "Origin: http://127.0.0.1:8080\r\nSec-WebSocket-Version: 13\r\n\r\n";

}  // namespace

TEST_CASE("http_head: a request head parses whole or a byte at a time, stopping at its end") {
  const std::string text = std::string(kUpgrade) + "\x81\x85rest";
  HttpHeadParser whole;
  size_t used = 0;
  REQUIRE(whole.feed(bytesOf(text), used) == HttpHeadParser::State::done);
  CHECK(used == kUpgrade.size());
  HttpHeadParser slow;
  size_t total = 0;
  for (size_t k = 0; k < text.size() && slow.state() == HttpHeadParser::State::more; ++k) {
    size_t one = 0;
    slow.feed(bytesOf(std::string_view(text).substr(k, 1)), one);
    total += one;
  }
  CHECK(total == kUpgrade.size());
  for (const HttpHeadParser* p : {&whole, &slow}) {
    const HttpRequest& r = p->request();
    CHECK(r.method == "GET");
    CHECK(r.target == "/ws");
    CHECK(r.host == "127.0.0.1:8080");
    CHECK(r.origin == "http://127.0.0.1:8080");
    CHECK(r.upgrade);
    CHECK(r.ws_key == "dGhlIHNhbXBsZSBub25jZQ==");
    CHECK(r.ws_version == "13");
    REQUIRE(r.header("connection") != nullptr);
    CHECK(*r.header("connection") == "keep-alive, Upgrade");
    CHECK(!handshakeRefusal(r).has_value());
  }
  const HttpHeadParser plain = parsed("HEAD /app.js?x=1 HTTP/1.0\nX-A:\t b \n\n");
  REQUIRE(plain.state() == HttpHeadParser::State::done);
  CHECK(plain.request().method == "HEAD");
  CHECK(plain.request().minor_version == 0);
  CHECK(!plain.request().upgrade);
  CHECK(*plain.request().header("x-a") == "b");
}

TEST_CASE("http_head: the handshake's accept key is RFC 6455's example") {
  CHECK(websocketAccept("dGhlIHNhbXBsZSBub25jZQ==") == "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=");
}

TEST_CASE("http_head: SHA-1 and base64 give the standards' test vectors") {
  CHECK(hex(sha1("")) == "da39a3ee5e6b4b0d3255bfef95601890afd80709");
  CHECK(hex(sha1("abc")) == "a9993e364706816aba3e25717850c26c9cd0d89d");
  CHECK(hex(sha1("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")) ==
        "84983e441c3bd26ebaae4aa1f95129e5e54670f1");
  CHECK(hex(sha1(std::string(1000000, 'a'))) == "34aa973cd4c4daa4f61eeb2bdbad27316534016f");
  // 55, 56 and 64 bytes: the padding's edges.
  CHECK(hex(sha1(std::string(55, 'a'))) == "c1c8bbdc22796e28c0e15163d20899b65621d65a");
  CHECK(hex(sha1(std::string(64, 'a'))) == "0098ba824b5c16427bd7a1122a5a442a25ec644d");
  for (const auto& [plain, coded] : {std::pair<std::string, std::string>{"", ""},
                                     {"f", "Zg=="},
                                     {"fo", "Zm8="},
                                     {"foo", "Zm9v"},
                                     {"foob", "Zm9vYg=="},
                                     {"fooba", "Zm9vYmE="},
                                     {"foobar", "Zm9vYmFy"}}) {
    CHECK(base64(bytesOf(plain)) == coded);
    CHECK(unbase64(coded) == plain);
  }
  for (const char* bad : {"Zg=", "Z===", "Zg=a", "Zm9v!A==", "Zg==Zg=="})
    CHECK_MESSAGE(!unbase64(bad).has_value(), bad);
}

TEST_CASE("http_head: malformed request lines are refused with line and column") {
  checkRefused("\r\n", 400, "line 1, column 1: an empty request line");
  checkRefused("GET\r\n\r\n", 400, "a request line is METHOD TARGET HTTP/1.1");
  checkRefused("GET / HTTP/1.1 x\r\n\r\n", 400, "a request line is METHOD TARGET HTTP/1.1");
  checkRefused("G(T / HTTP/1.1\r\n\r\n", 400, "line 1, column 1: not a method");
  checkRefused("ABCDEFGHIJKLMNOPQ / HTTP/1.1\r\n\r\n", 400, "not a method");
  checkRefused("GET http://x/ HTTP/1.1\r\n\r\n", 400, "column 5: the target must start with /");
  checkRefused("GET /a\x01 HTTP/1.1\r\n\r\n", 400, "column 7: a control or non-ASCII byte");
  checkRefused("GET /\xff HTTP/1.1\r\n\r\n", 400, "a control or non-ASCII byte");
  checkRefused("GET / HTTP/9.9\r\n\r\n", 505, "column 7: HTTP/1.1 only");
  checkRefused("GET / FOO/1.1\r\n\r\n", 400, "not an HTTP version");
  checkRefused("GET / HTTP/1.1\rX\r\n\r\n", 400, "a CR not followed by LF");
}

TEST_CASE("http_head: malformed headers are refused with line and column") {
  checkRefused("GET / HTTP/1.1\r\nHost: a\r\nNoColon\r\n\r\n", 400,
               "line 3, column 1: a header line without a colon");
  checkRefused("GET / HTTP/1.1\r\nHost: a\r\n folded\r\n\r\n", 400, "a folded header line");
  checkRefused("GET / HTTP/1.1\r\n: x\r\n\r\n", 400, "a header without a name");
  checkRefused("GET / HTTP/1.1\r\nHost : a\r\n\r\n", 400, "line 2, column 5: not a header name");
  checkRefused("GET / HTTP/1.1\r\nHost: a\x01z\r\n\r\n", 400,
               "line 2, column 8: a control character in host");
  checkRefused("GET / HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n", 400, "two Host headers");
  checkRefused("GET / HTTP/1.1\r\nX: y\r\n\r\n", 400, "line 3, column 1: no Host header");
  checkRefused("GET / HTTP/1.1\r\nHost: a\r\nContent-Length: -5\r\n\r\n", 400,
               "Content-Length is not a number");
  checkRefused("GET / HTTP/1.1\r\nHost: a\r\nContent-Length: 10\r\n\r\n", 413, "a request body");
  checkRefused("GET / HTTP/1.1\r\nHost: a\r\nTransfer-Encoding: chunked\r\n\r\n", 501,
               "Transfer-Encoding");
  CHECK(parsed("GET / HTTP/1.1\r\nHost: a\r\nContent-Length: 000\r\n\r\n").state() ==
        HttpHeadParser::State::done);
}

TEST_CASE("http_head: the caps on head bytes, line length and header count") {
  HeadLimits limits;
  limits.head_bytes = 200;
  limits.line_bytes = 64;
  limits.header_count = 3;
  checkRefused("GET /" + std::string(100, 'a') + " HTTP/1.1\r\n\r\n", 414,
               "line 1, column 65: a line over 64 bytes", limits);
  checkRefused("GET / HTTP/1.1\r\nX: " + std::string(100, 'a') + "\r\n\r\n", 431,
               "line 2, column 65: a line over 64 bytes", limits);
  checkRefused("GET / HTTP/1.1\r\nHost: a\r\nA: 1\r\nB: 2\r\nC: 3\r\n\r\n", 431,
               "line 5, column 1: more than 3 headers", limits);
  std::string many = "GET / HTTP/1.1\r\n";
  for (int k = 0; k < 10; ++k)
    many += "X: " + std::string(40, 'a') + "\r\n";
  limits.header_count = 64;
  checkRefused(many, 431, "the request head is over 200 bytes", limits);
  // The default caps: 8 KiB of head, a line of 4 KiB, 64 headers.
  checkRefused("GET / HTTP/1.1\r\nX-Long: " + std::string(100000, 'a') + "\r\n\r\n", 431,
               "a line over 4096 bytes");
}

TEST_CASE("http_head: the handshake's own rules refuse an upgrade") {
  const auto refusalOf = [](const std::string& text) {
    const HttpHeadParser p = parsed(text);
    REQUIRE(p.state() == HttpHeadParser::State::done);
    CHECK(p.request().upgrade);
    return handshakeRefusal(p.request());
  };
  const std::string base = "Host: a\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n";
  const std::string key = "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n";
  const auto post =
      refusalOf("POST /ws HTTP/1.1\r\n" + base + key + "Sec-WebSocket-Version: 13\r\n\r\n");
  REQUIRE(post.has_value());
  CHECK(post->status == 400);
  CHECK(post->body.find("GET") != std::string::npos);
  const auto old =
      refusalOf("GET /ws HTTP/1.0\r\n" + base + key + "Sec-WebSocket-Version: 13\r\n\r\n");
  REQUIRE(old.has_value());
  CHECK(old->body.find("HTTP/1.1") != std::string::npos);
  const auto short_key =
      refusalOf("GET /ws HTTP/1.1\r\n" + base +
                "Sec-WebSocket-Key: c2hvcnQ=\r\nSec-WebSocket-Version: 13\r\n\r\n");
  REQUIRE(short_key.has_value());
  CHECK(short_key->body.find("16 bytes") != std::string::npos);
  const auto no_key =
      refusalOf("GET /ws HTTP/1.1\r\n" + base + "Sec-WebSocket-Version: 13\r\n\r\n");
  REQUIRE(no_key.has_value());
  CHECK(no_key->status == 400);
  const auto version =
      refusalOf("GET /ws HTTP/1.1\r\n" + base + key + "Sec-WebSocket-Version: 8\r\n\r\n");
  REQUIRE(version.has_value());
  CHECK(version->status == 426);
  REQUIRE(version->headers.size() == 1);
  CHECK(version->headers[0].second == "13");
  // Without Connection: upgrade it is a plain request.
  CHECK(!parsed("GET /ws HTTP/1.1\r\nHost: a\r\nUpgrade: websocket\r\n\r\n").request().upgrade);
}

TEST_CASE("http_head: an answer's head names its length and closes the connection") {
  HttpAnswer a;
  a.status = 404;
  a.reason = "Not Found";
  a.body = "nope\n";
  a.headers.emplace_back("X-Test", "a\r\nInjected: yes");
  CHECK(answerHead(a) ==
        "HTTP/1.1 404 Not Found\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: 5\r\n"
        "X-Test: aInjected: yes\r\nConnection: close\r\n\r\n");
  a.shared_body = std::make_shared<const std::string>(1000, 'x');
  CHECK(answerHead(a).find("Content-Length: 1000\r\n") != std::string::npos);
}

}  // namespace toon::web
