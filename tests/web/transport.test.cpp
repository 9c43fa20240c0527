// SPDX-License-Identifier: GPL-3.0-or-later
#include "transport.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>

#include "ws_frame.h"

namespace toon::web {
namespace {

using Clock = std::chrono::steady_clock;

std::span<const uint8_t> bytesOf(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

// Waits for `done` to hold, checking every 5 ms, for at most `seconds`.
template <class F>
bool waitFor(F done, double seconds = 10.0) {
  const Clock::time_point until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(seconds));
  while (!done()) {
    if (Clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// A blocking loopback client; every read gives up after 10 s.
class Client {
 public:
  explicit Client(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    timeval tv{10, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  }
  ~Client() { ::close(fd_); }
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  bool connected() const { return connected_; }
  void setReceiveBuffer(int bytes) { setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes); }
  void shutdownWrite() { ::shutdown(fd_, SHUT_WR); }
  void write(std::string_view bytes) { ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL); }
  // Everything until the peer ends the stream (or 10 s pass): what it sent.
  std::string readAll() {
    std::string out;
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) break;
      out.append(buf, static_cast<size_t>(n));
    }
    return out;
  }
  // Whether the peer ended the stream (EOF or reset) rather than the 10 s passing.
  bool ended() {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n == 0) return true;
      if (n < 0) return errno == ECONNRESET;
    }
  }
  std::string readExactly(size_t n) {
    std::string out;
    char buf[4096];
    while (out.size() < n) {
      const ssize_t got = ::recv(fd_, buf, std::min(sizeof buf, n - out.size()), 0);
      if (got <= 0) break;
      out.append(buf, static_cast<size_t>(got));
    }
    return out;
  }
  // Opens a WebSocket; returns the answer's status line.
  std::string upgrade() {
    write(
        "GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n");
    std::string head;
    while (head.find("\r\n\r\n") == std::string::npos) {
      const std::string b = readExactly(1);
      if (b.empty()) break;
      head += b;
    }
    accept_line_ok_ =
        head.find("Sec-WebSocket-Accept: s3pPLMBiTxaQ9kYGzzhZRbK+xOo=\r\n") != std::string::npos;
    return head.substr(0, head.find("\r\n"));
  }
  bool acceptOk() const { return accept_line_ok_; }
  void sendFrame(int opcode, std::string_view payload) {
    write(wsClientFrame(opcode, payload, {1, 2, 3, 4}));
  }
  // The next frame from the server: (opcode, payload); opcode -1 where the stream ended.
  std::pair<int, std::string> frame() {
    const std::string head = readExactly(2);
    if (head.size() < 2) return {-1, ""};
    uint64_t n = static_cast<uint8_t>(head[1]) & 0x7f;
    if (n == 126 || n == 127) {
      const std::string ext = readExactly(n == 126 ? 2 : 8);
      n = 0;
      for (char c : ext)
        n = (n << 8) | static_cast<uint8_t>(c);
    }
    return {static_cast<uint8_t>(head[0]) & 0x0f, readExactly(static_cast<size_t>(n))};
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool accept_line_ok_ = false;
};

uint16_t closeCode(const std::string& payload) {
  return payload.size() < 2 ? 0
                            : static_cast<uint16_t>((static_cast<uint8_t>(payload[0]) << 8) |
                                                    static_cast<uint8_t>(payload[1]));
}

// An echo server: hello on open, each message sent back; records the handlers' calls.
struct Echo {
  std::mutex mutex;
  std::map<ConnId, std::string> calls;  // "o" opened, "m" message, "c" closed, in order
  std::unique_ptr<Transport> transport;
  std::atomic<bool> hold{false};  // messages wait while set
  std::atomic<int> busy{0};

  Transport::Handlers handlers() {
    Transport::Handlers h;
    h.http = [](const HttpRequest& r) {
      HttpAnswer a;
      if (r.target != "/") {
        a.status = 404;
        a.reason = "Not Found";
        a.body = "not found\n";
        return a;
      }
      a.type = "text/html";
      a.shared_body = std::make_shared<const std::string>("<p>page</p>");
      a.headers.emplace_back("X-Page", "yes");
      return a;
    };
    h.upgrade = [](const HttpRequest& r) -> std::optional<HttpAnswer> {
      if (r.target == "/ws") return std::nullopt;
      HttpAnswer a;
      a.status = 403;
      a.reason = "Forbidden";
      return a;
    };
    h.opened = [this](ConnId id) {
      record(id, "o");
      transport->send(id, kWsText, bytesOf("hello"));
    };
    h.message = [this](ConnId id, int opcode, std::string_view payload) {
      record(id, "m");
      ++busy;
      waitFor([this] { return !hold.load(); }, 20.0);
      --busy;
      if (payload == "flood") {
        // A turn's audio for a client that never reads: sent until the transport says no.
        const std::string chunk(16384, 'a');
        for (int k = 0; k < 4096 && transport->send(id, kWsBinary, bytesOf(chunk)); ++k) {
        }
        return;
      }
      transport->send(id, opcode, bytesOf(payload));
    };
    h.closed = [this](ConnId id) { record(id, "c"); };
    h.full_text = "full";
    h.idle_text = "idle";
    return h;
  }
  void record(ConnId id, const char* what) {
    const std::lock_guard<std::mutex> lock(mutex);
    calls[id] += what;
  }
  std::map<ConnId, std::string> callsNow() {
    const std::lock_guard<std::mutex> lock(mutex);
    return calls;
  }
};

std::unique_ptr<Echo> startEcho(TransportLimits limits) {
  auto echo = std::make_unique<Echo>();
  auto t = Transport::start("127.0.0.1", 0, limits, echo->handlers());
  REQUIRE(t.ok());
  echo->transport = std::move(t.value());
  return echo;
}

}  // namespace

TEST_CASE("transport: plain requests are answered from the handler, HEAD without a body") {
  auto echo = startEcho({});
  const int port = echo->transport->port();
  CHECK(port > 0);
  Client get(port);
  get.write("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  const std::string answer = get.readAll();
  CHECK(answer.rfind("HTTP/1.1 200 OK\r\n", 0) == 0);
  CHECK(answer.find("Content-Length: 11\r\nX-Page: yes\r\nConnection: close\r\n\r\n<p>page</p>") !=
        std::string::npos);
  Client head(port);
  head.write("HEAD / HTTP/1.1\r\nHost: x\r\n\r\n");
  const std::string head_answer = head.readAll();
  CHECK(head_answer.find("Content-Length: 11\r\n") != std::string::npos);
  CHECK(head_answer.size() == head_answer.find("\r\n\r\n") + 4);
  Client junk(port);
  junk.write("GET / HTTP/9.9\r\n\r\n");
  CHECK(junk.readAll().rfind("HTTP/1.1 505 ", 0) == 0);
  Client forbidden(port);
  forbidden.write(
      "GET /other HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n");
  CHECK(forbidden.readAll().rfind("HTTP/1.1 403 ", 0) == 0);
  CHECK(echo->transport->stats().http == 4);
}

TEST_CASE("transport: a client that shuts its side after the request still gets the answer") {
  auto echo = startEcho({});
  for (int k = 0; k < 5; ++k) {
    Client c(echo->transport->port());
    c.write("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
    c.shutdownWrite();
    CHECK(c.readAll().find("<p>page</p>") != std::string::npos);
  }
  CHECK(waitFor([&] { return echo->transport->stats().connections == 0; }));
}

TEST_CASE("transport: a WebSocket session echoes, answers pings and closes cleanly") {
  auto echo = startEcho({});
  {
    Client c(echo->transport->port());
    CHECK(c.upgrade() == "HTTP/1.1 101 Switching Protocols");
    CHECK(c.acceptOk());
    CHECK(c.frame() == std::pair<int, std::string>{kWsText, "hello"});
    c.sendFrame(kWsText, "hi there");
    CHECK(c.frame() == std::pair<int, std::string>{kWsText, "hi there"});
    c.sendFrame(kWsBinary, std::string(3000, 'b'));
    CHECK(c.frame() == std::pair<int, std::string>{kWsBinary, std::string(3000, 'b')});
    c.sendFrame(kWsPing, "are you there");
    CHECK(c.frame() == std::pair<int, std::string>{kWsPong, "are you there"});
    c.sendFrame(kWsClose, wsClosePayload(1000, "bye"));
    const auto [op, payload] = c.frame();
    CHECK(op == kWsClose);
    CHECK(closeCode(payload) == 1000);
    CHECK(c.ended());
  }
  CHECK(waitFor([&] { return echo->transport->stats().connections == 0; }));
  CHECK(waitFor([&] {
    const auto calls = echo->callsNow();
    return calls.size() == 1 && calls.begin()->second == "ommc";
  }));
  CHECK(echo->transport->stats().sessions == 0);
}

TEST_CASE("transport: a frame header claiming 2 GiB is refused (1009) before its payload") {
  auto echo = startEcho({});
  Client c(echo->transport->port());
  c.upgrade();
  c.frame();  // hello
  std::string head = "\x81\xff";
  for (int shift = 56; shift >= 0; shift -= 8)
    head += static_cast<char>((uint64_t{2147483648ull} >> shift) & 0xff);
  head += "\x01\x02\x03\x04";
  c.write(head);
  const auto [op, payload] = c.frame();
  CHECK(op == kWsClose);
  CHECK(closeCode(payload) == kWsTooBig);
  CHECK(payload.find("2147483648") != std::string::npos);
  c.write(std::string(1000, 'x'));  // (the lie goes on: nothing of it is read)
  CHECK(c.ended());
  CHECK(echo->transport->stats().oversized == 1);
}

TEST_CASE("transport: unmasked and interleaved frames are refused (1002)") {
  auto echo = startEcho({});
  {
    Client c(echo->transport->port());
    c.upgrade();
    c.frame();
    c.write(std::string("\x81\x02hi", 4));
    const auto [op, payload] = c.frame();
    CHECK(op == kWsClose);
    CHECK(closeCode(payload) == kWsProtocolError);
    CHECK(payload.find("unmasked") != std::string::npos);
  }
  Client d(echo->transport->port());
  d.upgrade();
  d.frame();
  d.write(wsClientFrame(kWsText, "a", {1, 2, 3, 4}, false) +
          wsClientFrame(kWsBinary, "b", {1, 2, 3, 4}));
  const auto [op, payload] = d.frame();
  CHECK(closeCode(payload) == kWsProtocolError);
  CHECK(payload.find("inside a fragmented one") != std::string::npos);
}

TEST_CASE("transport: past max_sessions a session is told full and closed (1013)") {
  TransportLimits limits;
  limits.max_sessions = 1;
  auto echo = startEcho(limits);
  Client first(echo->transport->port());
  first.upgrade();
  CHECK(first.frame().second == "hello");
  Client second(echo->transport->port());
  CHECK(second.upgrade() == "HTTP/1.1 101 Switching Protocols");
  CHECK(second.frame() == std::pair<int, std::string>{kWsText, "full"});
  const auto [op, payload] = second.frame();
  CHECK(op == kWsClose);
  CHECK(closeCode(payload) == kWsTryLater);
  second.sendFrame(kWsClose, wsClosePayload(1000, ""));
  CHECK(second.ended());
  CHECK(echo->transport->stats().refused_full == 1);
  // The first is unaffected.
  first.sendFrame(kWsText, "still here");
  CHECK(first.frame().second == "still here");
}

TEST_CASE("transport: a head not complete in head_seconds is dropped, counted from accept") {
  TransportLimits limits;
  limits.head_seconds = 0.3;
  auto echo = startEcho(limits);
  Client c(echo->transport->port());
  c.write("GET / HTTP/1.1\r\n");
  c.write("X: 1\r\n");  // (trickling more does not extend it)
  CHECK(c.ended());
  CHECK(waitFor([&] { return echo->transport->stats().dropped_head_timeout == 1; }));
}

TEST_CASE("transport: a close the peer never answers is cut after close_seconds") {
  TransportLimits limits;
  limits.close_seconds = 0.3;
  auto echo = startEcho(limits);
  Client c(echo->transport->port());
  c.upgrade();
  c.frame();
  ConnId id = 0;
  REQUIRE(waitFor([&] { return !echo->callsNow().empty(); }));
  id = echo->callsNow().begin()->first;
  echo->transport->close(id, 1000, "done");
  CHECK(!echo->transport->send(id, kWsText, bytesOf("after the close")));
  const auto [op, payload] = c.frame();
  CHECK(op == kWsClose);
  CHECK(payload.substr(2) == "done");
  CHECK(c.ended());  // never answered: cut
  CHECK(waitFor([&] { return echo->callsNow()[id] == "oc"; }));
}

TEST_CASE("transport: an idle session is told and closed, a quiet one pinged") {
  TransportLimits limits;
  limits.idle_seconds = 0.6;
  limits.ping_seconds = 0.2;
  auto echo = startEcho(limits);
  Client c(echo->transport->port());
  c.upgrade();
  c.frame();
  auto f = c.frame();
  CHECK(f.first == kWsPing);
  while (f.first == kWsPing) {
    c.sendFrame(kWsPong, f.second);  // pongs do not count as messages
    f = c.frame();
  }
  CHECK(f == std::pair<int, std::string>{kWsText, "idle"});
  const auto [op, payload] = c.frame();
  CHECK(op == kWsClose);
  CHECK(closeCode(payload) == 1000);
}

TEST_CASE("transport: a client that never reads is dropped, another unaffected") {
  TransportLimits limits;
  limits.send_queue_bytes = 256 << 10;
  auto echo = startEcho(limits);
  Client slow(echo->transport->port());
  slow.setReceiveBuffer(4096);
  slow.upgrade();
  Client fine(echo->transport->port());
  fine.upgrade();
  CHECK(fine.frame().second == "hello");
  slow.sendFrame(kWsText, "flood");  // and never reads again
  CHECK(waitFor([&] { return echo->transport->stats().dropped_slow == 1; }));
  CHECK(waitFor([&] { return echo->transport->stats().sessions == 1; }));
  fine.sendFrame(kWsText, "ping me");
  CHECK(fine.frame().second == "ping me");
  CHECK(echo->transport->stats().queued_bytes < (64u << 10));
}

TEST_CASE("transport: the page is answered while every worker is busy and every slot full") {
  TransportLimits limits;
  limits.max_sessions = 1;
  limits.workers = 1;
  auto echo = startEcho(limits);
  echo->hold = true;
  Client session(echo->transport->port());
  session.upgrade();
  session.frame();
  session.sendFrame(kWsText, "a long turn");
  REQUIRE(waitFor([&] { return echo->busy.load() == 1; }));
  Client get(echo->transport->port());
  get.write("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  CHECK(get.readAll().find("<p>page</p>") != std::string::npos);
  Client full(echo->transport->port());
  full.upgrade();
  CHECK(full.frame().second == "full");
  echo->hold = false;
  CHECK(session.frame().second == "a long turn");
}

TEST_CASE("transport: past max_connections a socket is accepted and closed") {
  TransportLimits limits;
  limits.max_connections = 2;
  auto echo = startEcho(limits);
  Client a(echo->transport->port());
  Client b(echo->transport->port());
  REQUIRE(waitFor([&] { return echo->transport->stats().connections == 2; }));
  Client c(echo->transport->port());
  CHECK(c.ended());
  CHECK(echo->transport->stats().refused_connections == 1);
}

TEST_CASE("transport: messages arrive in order, one handler at a time per session") {
  auto echo = startEcho({});
  Client c(echo->transport->port());
  c.upgrade();
  c.frame();
  std::string burst;
  for (int k = 0; k < 50; ++k)
    burst += wsClientFrame(kWsText, std::to_string(k), {9, 8, 7, 6});
  c.write(burst);
  bool in_order = true;
  for (int k = 0; k < 50; ++k)
    in_order &= c.frame().second == std::to_string(k);
  CHECK(in_order);
}

TEST_CASE("transport: stopping closes the sessions (1001) and runs their closed handlers") {
  auto echo = startEcho({});
  Client c(echo->transport->port());
  c.upgrade();
  c.frame();
  REQUIRE(waitFor([&] { return !echo->callsNow().empty(); }));
  echo->transport.reset();
  const auto [op, payload] = c.frame();
  CHECK(op == kWsClose);
  CHECK(closeCode(payload) == kWsGoingAway);
  CHECK(echo->callsNow().begin()->second == "oc");
}

TEST_CASE("transport: a port in use is one line") {
  auto echo = startEcho({});
  const auto again =
      Transport::start("127.0.0.1", echo->transport->port(), {}, Transport::Handlers{});
  REQUIRE(!again.ok());
  CHECK(again.error().text().find("cannot listen on 127.0.0.1:") != std::string::npos);
}

}  // namespace toon::web
