// A small WebSocket client (RFC 6455, plain POSIX sockets with TCP_NODELAY: a client that writes a
// frame's header and payload apart waits out delayed ACKs, 40 ms a line) of the serve protocol, for
// the load test (`toonface bench serve`) and the tests: connect, send lines, take the server's
// messages in order with the time each arrived. SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "toon/base/result.h"

namespace toon::web {

class Client {
 public:
  struct Message {
    std::chrono::steady_clock::time_point at;  // when it arrived
    int opcode = 0;                            // 1 text, 2 binary
    std::string bytes;
  };

  // Connects to ws://host:port/ws (IPv4); fails saying which step failed: the address, the
  // connection (with the system's reason) or the handshake (with the server's status line).
  static base::Result<std::unique_ptr<Client>> connect(const std::string& host, int port);
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  // Sends one text message; false where the connection is gone.
  bool send(const std::string& text);
  // The next message, waiting at most `seconds`; nullopt on a timeout or once the server closed.
  std::optional<Message> next(double seconds);
  bool closed() const;

 private:
  Client() = default;
  void readLoop();

  int fd_ = -1;
  std::thread reader_;
  std::mutex write_mutex_;
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<Message> messages_;
  bool closed_ = false;
};

}  // namespace toon::web
