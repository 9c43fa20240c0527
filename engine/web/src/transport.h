// toon::web::Transport: serve's own HTTP/1.1 + WebSocket server on POSIX sockets, safe among
// strangers. One I/O thread (epoll, non-blocking sockets) reads request heads, answers plain
// requests from memory, does the WebSocket handshake, decodes frames and writes every byte; a
// pool of worker threads runs the session handlers, which may take long (a turn). Every buffer has
// a cap, every wait a deadline: a head not complete in head_seconds is dropped (from accept, not
// per byte), a client that lets send_queue_bytes pile up is dropped, a close not answered is cut
// after close_seconds. Private to toon_web.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "http_head.h"
#include "toon/base/result.h"

namespace toon::web {

struct TransportLimits {
  int max_connections = 512;    // sockets at once, all kinds; past it, accept-and-close
  int max_sessions = 32;        // WebSocket sessions; past it the upgrade is answered, the session
                                // told "full" (Handlers::full_text) and closed (1013)
  size_t head_bytes = 8192;     // an HTTP request head
  double head_seconds = 5.0;    // a request head not complete in this time (from accept): dropped
  size_t message_bytes = 4096;  // a WebSocket message (assembled) larger: 1009
  size_t send_queue_bytes = 4 << 20;  // per connection; a client that lets more pile up is
                                      // dropped (it does not keep up), others unaffected
  double close_seconds = 5.0;         // after we send a close, the socket is cut this long later
  double idle_seconds = 300.0;        // no message (pongs aside) for this long: closed (1000)
  double ping_seconds = 30.0;         // a quiet session is pinged this often
  int workers = 0;                    // 0: max_sessions (a turn may wait on the voice's lock)
  double answer_seconds = 30.0;       // an HTTP answer the client has not taken in this time: cut
  int queued_messages = 8;  // messages read ahead of a busy session's handler; past it its
                            // socket is not read until the handler catches up
};

using ConnId = uint64_t;  // never reused in a process

class Transport {
 public:
  struct Handlers {
    // Answers a plain request; called on the I/O thread: must be quick (files in memory). The
    // transport drops the body for HEAD.
    std::function<HttpAnswer(const HttpRequest&)> http;
    // A WebSocket upgrade: nullopt accepts it; an answer refuses it (403 …). I/O thread, quick.
    std::function<std::optional<HttpAnswer>(const HttpRequest&)> upgrade;
    // Worker thread, in order per connection, never two at once for one connection:
    std::function<void(ConnId)> opened;  // after the handshake (send hello)
    std::function<void(ConnId, int opcode, std::string_view payload)> message;  // may take long
    std::function<void(ConnId)> closed;  // last call for the id
    // Text messages the transport itself sends before its own closes ("" for none): to a session
    // turned away as full (before 1013) and to one closed as idle (before 1000).
    std::string full_text;
    std::string idle_text;
  };

  // Listens on host:port (0: any free port) and starts the I/O thread and the workers. Fails
  // with one line where the address cannot be listened on.
  static base::Result<std::unique_ptr<Transport>> start(const std::string& host, int port,
                                                        TransportLimits limits, Handlers handlers);
  ~Transport();  // stops (sessions get 1001), closes everything, runs the closed handlers, joins
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  // Any thread, never blocks: queues one message (`opcode` kWsText or kWsBinary, `bytes` its
  // payload); false where the connection is gone, closing, or was dropped for exceeding
  // send_queue_bytes.
  bool send(ConnId id, int opcode, std::span<const uint8_t> bytes);
  // Any thread: queues a close frame (`code`, `why` cut to 123 bytes); the socket is cut when the
  // peer answers or close_seconds later.
  void close(ConnId id, uint16_t code, std::string_view why);
  // The port it listens on.
  int port() const;

  struct Stats {
    int connections = 0;               // sockets open now
    int sessions = 0;                  // WebSocket sessions open now
    int64_t accepted = 0;              // sockets accepted in all
    int64_t refused_connections = 0;   // closed at accept: max_connections open already
    int64_t refused_full = 0;          // sessions turned away: max_sessions open already
    int64_t dropped_slow = 0;          // cut for exceeding send_queue_bytes
    int64_t dropped_head_timeout = 0;  // cut for a head not complete in head_seconds
    int64_t oversized = 0;             // closed with 1009
    int64_t protocol_errors = 0;       // closed with 1002 (or a refused head)
    int64_t http = 0;                  // HTTP answers written (refusals included, 101 not)
    size_t queued_bytes = 0;           // bytes queued to send, all connections
  };
  Stats stats() const;

  struct Impl;

 private:
  explicit Transport(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace toon::web
