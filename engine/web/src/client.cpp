// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/web/client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <random>

namespace toon::web {
namespace {

// The largest message the client takes (the server's audio chunks are a few kB).
constexpr uint64_t kMaxMessageBytes = 16u << 20;

bool readAll(int fd, void* out, size_t n) {
  auto* p = static_cast<char*>(out);
  while (n > 0) {
    const ssize_t got = ::recv(fd, p, n, 0);
    if (got <= 0) return false;
    p += got;
    n -= static_cast<size_t>(got);
  }
  return true;
}

bool writeAll(int fd, const std::string& bytes) {
  size_t at = 0;
  while (at < bytes.size()) {
    const ssize_t put = ::send(fd, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
    if (put <= 0) return false;
    at += static_cast<size_t>(put);
  }
  return true;
}

}  // namespace

base::Result<std::unique_ptr<Client>> Client::connect(const std::string& host, int port) {
  const std::string where = "ws://" + host + ":" + std::to_string(port) + "/ws";
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1)
    return base::plainError(where + ": not an IPv4 address");
  std::unique_ptr<Client> c(new Client());
  c->fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (c->fd_ < 0) return base::plainError(where + ": " + std::strerror(errno));
  const int one = 1;
  setsockopt(c->fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  if (::connect(c->fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0)
    return base::plainError("cannot connect to " + where + ": " + std::strerror(errno));
  // (the key need not be secret: the server only echoes its hash)
  const std::string request = "GET /ws HTTP/1.1\r\nHost: " + host + ":" + std::to_string(port) +
                              "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                              "Sec-WebSocket-Key: dG9vbmZhY2UgYmVuY2ghIQ==\r\n"
                              "Sec-WebSocket-Version: 13\r\n\r\n";
  if (!writeAll(c->fd_, request)) return base::plainError(where + ": the handshake failed");
  std::string head;
  char ch = 0;
  while (head.size() < 8192 && head.find("\r\n\r\n") == std::string::npos) {
    if (!readAll(c->fd_, &ch, 1)) return base::plainError(where + ": the server closed");
    head += ch;
  }
  if (head.rfind("HTTP/1.1 101", 0) != 0)
    return base::plainError(where + ": the server answered " + head.substr(0, head.find('\r')));
  c->reader_ = std::thread([p = c.get()] { p->readLoop(); });
  return c;
}

Client::~Client() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
  if (reader_.joinable()) reader_.join();
  if (fd_ >= 0) ::close(fd_);
}

bool Client::send(const std::string& text) {
  if (closed()) return false;
  static thread_local std::mt19937 random{std::random_device{}()};
  std::string frame;
  frame += static_cast<char>(0x81);  // FIN, text
  const uint64_t n = text.size();
  if (n < 126) {
    frame += static_cast<char>(0x80 | n);
  } else if (n < 65536) {
    frame += static_cast<char>(0x80 | 126);
    frame += static_cast<char>(n >> 8);
    frame += static_cast<char>(n & 0xff);
  } else {
    frame += static_cast<char>(0x80 | 127);
    for (int i = 7; i >= 0; --i)
      frame += static_cast<char>((n >> (8 * i)) & 0xff);
  }
  const uint32_t key = random();
  char mask[4];
  std::memcpy(mask, &key, 4);
  frame.append(mask, 4);
  for (size_t i = 0; i < text.size(); ++i)
    frame += static_cast<char>(text[i] ^ mask[i % 4]);
  const std::lock_guard<std::mutex> lock(write_mutex_);
  return writeAll(fd_, frame);
}

void Client::readLoop() {
  while (true) {
    unsigned char h[2];
    if (!readAll(fd_, h, 2)) break;
    uint64_t n = h[1] & 0x7f;
    if (n == 126 || n == 127) {
      unsigned char ext[8];
      const size_t k = n == 126 ? 2 : 8;
      if (!readAll(fd_, ext, k)) break;
      n = 0;
      for (size_t i = 0; i < k; ++i)
        n = n << 8 | ext[i];
    }
    if ((h[1] & 0x80) != 0 || n > kMaxMessageBytes) break;  // a server never masks
    std::string payload(n, '\0');
    if (n > 0 && !readAll(fd_, payload.data(), n)) break;
    const int opcode = h[0] & 0x0f;
    if (opcode == 8) break;
    if (opcode != 1 && opcode != 2) continue;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      messages_.push_back({std::chrono::steady_clock::now(), opcode, std::move(payload)});
    }
    arrived_.notify_all();
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  arrived_.notify_all();
}

std::optional<Client::Message> Client::next(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  arrived_.wait_for(lock, std::chrono::duration<double>(seconds),
                    [this] { return !messages_.empty() || closed_; });
  if (messages_.empty()) return std::nullopt;
  Message m = std::move(messages_.front());
  messages_.pop_front();
  return m;
}

bool Client::closed() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

}  // namespace toon::web
