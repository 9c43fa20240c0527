// SPDX-License-Identifier: GPL-3.0-or-later
#include "transport.h"

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

#include "ws_frame.h"

namespace toon::web {
namespace {

using Clock = std::chrono::steady_clock;

constexpr uint64_t kListenKey = 0;           // epoll key of the listening socket
constexpr uint64_t kWakeKey = ~uint64_t{0};  // epoll key of the eventfd other threads write
constexpr size_t kReadBytes = 16384;         // one read; a session's reads stop at its task cap
constexpr int kReadsPerEvent = 4;            // reads per readable event (fairness)
constexpr int kTickMs = 50;                  // the timers' resolution
constexpr int kListenBacklog = 512;
constexpr size_t kMaxDiscardBytes = 65536;  // read after a request or our close, then cut

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::span<const uint8_t> bytesOf(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

std::string frameOf(int opcode, std::span<const uint8_t> payload) {
  std::string out;
  out.reserve(payload.size() + 10);
  appendWsFrame(out, opcode, payload);
  return out;
}

// Where a connection is in its life.
enum class Phase {
  head,       // reading a request head (head_seconds from accept)
  answering,  // writing an HTTP answer (answer_seconds), then lingering
  lingering,  // our side shut for writing; reading until the peer's end (close_seconds)
  session,    // a WebSocket, open
  closing,    // a WebSocket after our close frame: until the peer's (close_seconds)
};

struct Task {
  enum class Kind { opened, message, closed };
  Kind kind = Kind::opened;
  int opcode = 0;
  std::string payload;
};

struct Conn {
  ConnId id = 0;
  int fd = -1;
  // The I/O thread's alone:
  Phase phase = Phase::head;
  Clock::time_point deadline;      // the current phase's
  Clock::time_point last_message;  // a data message (sessions)
  Clock::time_point last_heard;    // any frame (sessions)
  Clock::time_point last_ping;
  std::unique_ptr<HttpHeadParser> parser;
  std::unique_ptr<WsDecoder> decoder;
  bool session = false;           // counted in sessions; opened was queued, closed will be
  bool head_request = false;      // HEAD: the answer has no body
  size_t discarded = 0;           // bytes read and thrown away after the request or our close
  bool peer_eof = false;          // the peer shut its side while we answer: not read again
  bool cut_when_written = false;  // the peer closed, or broke the protocol: cut once our close
                                  // frame is written
  uint32_t interest = 0;          // the epoll events asked for now
  std::string http_out;  // an HTTP answer's head (or the 101), written before anything else
  size_t http_off = 0;
  std::shared_ptr<const std::string> body;  // an HTTP answer's body
  size_t body_off = 0;
  std::string wbuf;  // frames taken from `queue`, being written
  size_t woff = 0;
  // Under Impl::mutex:
  std::string queue;   // frames queued, not yet taken by the I/O thread
  size_t pending = 0;  // queue + wbuf's unwritten bytes
  bool close_queued = false;
  Clock::time_point close_at;
  bool gone = false;     // the socket is closed
  bool dropped = false;  // over send_queue_bytes: to be cut
  bool dirty = false;    // listed in Impl::dirty
  // Under Impl::pool_mutex:
  std::deque<Task> tasks;
  bool scheduled = false;  // in Impl::ready or running
  std::atomic<int> queued_messages{0};
};

using ConnPtr = std::shared_ptr<Conn>;

}  // namespace

struct Transport::Impl {
  TransportLimits limits;
  Handlers handlers;
  int listen_fd = -1;
  int epoll_fd = -1;
  int wake_fd = -1;
  int port = 0;
  std::atomic<bool> stopping{false};
  std::thread io;
  std::vector<std::thread> workers;

  mutable std::mutex mutex;  // conns (written by the I/O thread only), Conn's shared part, stats
  std::unordered_map<ConnId, ConnPtr> conns;
  std::vector<ConnId> dirty;
  Stats stats;
  ConnId next_id = 1;

  std::mutex pool_mutex;
  std::condition_variable pool_cv;
  std::deque<ConnPtr> ready;
  bool pool_stop = false;

  bool accept_paused = false;
  Clock::time_point accept_resume;
  std::vector<uint8_t> read_buffer = std::vector<uint8_t>(kReadBytes);
  std::vector<WsEvent> ws_events;  // onFrames' scratch

  ~Impl() {
    for (int fd : {listen_fd, epoll_fd, wake_fd})
      if (fd >= 0) ::close(fd);
  }

  void wake() {
    const uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_fd, &one, sizeof one);
  }

  // Lists the connection for the I/O thread's attention; under mutex. Returns whether to wake it.
  bool markDirty(Conn& c) {
    if (c.dirty) return false;
    c.dirty = true;
    dirty.push_back(c.id);
    return true;
  }

  // Appends a whole frame to a connection's queue (any thread; under mutex). False where it is
  // gone or over its cap (then dropped).
  bool queueLocked(Conn& c, std::string_view frame) {
    if (c.gone || c.dropped) return false;
    if (c.pending + frame.size() > limits.send_queue_bytes) {
      c.dropped = true;
      ++stats.dropped_slow;
      return false;
    }
    c.queue += frame;
    c.pending += frame.size();
    stats.queued_bytes += frame.size();
    return true;
  }

  // The I/O thread's own frames (pongs, closes, the full and idle notices).
  void queueFrame(Conn& c, int opcode, std::string_view payload) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (c.close_queued) return;
    queueLocked(c, frameOf(opcode, bytesOf(payload)));
  }

  void queueClose(Conn& c, uint16_t code, std::string_view why) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!c.close_queued) {
        queueLocked(c, frameOf(kWsClose, bytesOf(wsClosePayload(code, why))));
        c.close_queued = true;
        c.close_at = Clock::now();
      }
    }
    if (c.phase == Phase::session || c.phase == Phase::head) {
      c.phase = Phase::closing;
      c.deadline = Clock::now() + seconds(limits.close_seconds);
    }
  }

  // ---- the worker pool -----------------------------------------------------------------------

  void enqueue(const ConnPtr& c, Task task) {
    const std::lock_guard<std::mutex> lock(pool_mutex);
    c->tasks.push_back(std::move(task));
    if (!c->scheduled) {
      c->scheduled = true;
      ready.push_back(c);
      pool_cv.notify_one();
    }
  }

  void work() {
    std::unique_lock<std::mutex> lock(pool_mutex);
    for (;;) {
      pool_cv.wait(lock, [this] { return !ready.empty() || pool_stop; });
      if (ready.empty()) return;  // stopping, and nothing left to run
      const ConnPtr c = ready.front();
      ready.pop_front();
      Task task = std::move(c->tasks.front());
      c->tasks.pop_front();
      lock.unlock();
      run(*c, task);
      lock.lock();
      if (c->tasks.empty()) {
        c->scheduled = false;
      } else {
        ready.push_back(c);
        pool_cv.notify_one();
      }
    }
  }

  void run(Conn& c, const Task& task) {
    try {
      switch (task.kind) {
        case Task::Kind::opened:
          if (handlers.opened) handlers.opened(c.id);
          break;
        case Task::Kind::message: {
          bool gone = false;
          {
            const std::lock_guard<std::mutex> lock(mutex);
            gone = c.gone || c.dropped || c.close_queued;
          }
          // (what a connection sent before it went is not worth a turn no one will see)
          if (!gone && handlers.message) handlers.message(c.id, task.opcode, task.payload);
          break;
        }
        case Task::Kind::closed:
          if (handlers.closed) handlers.closed(c.id);
          break;
      }
    } catch (...) {
      // A handler's failure ends its session, not the server.
      if (task.kind != Task::Kind::closed) {
        const std::lock_guard<std::mutex> lock(mutex);
        c.dropped = true;
        if (markDirty(c)) wake();
      }
    }
    if (task.kind == Task::Kind::message &&
        c.queued_messages.fetch_sub(1) == limits.queued_messages) {
      // The socket was not read while its handler was behind: read it again.
      const std::lock_guard<std::mutex> lock(mutex);
      if (markDirty(c)) wake();
    }
  }

  // ---- the I/O thread ------------------------------------------------------------------------

  void loop() {
    epoll_event evs[64];
    Clock::time_point next_tick = Clock::now();
    while (!stopping.load()) {
      const int n = epoll_wait(epoll_fd, evs, 64, kTickMs);
      for (int k = 0; k < n; ++k) {
        const uint64_t key = evs[k].data.u64;
        try {
          if (key == kListenKey) {
            acceptAll();
          } else if (key == kWakeKey) {
            uint64_t count = 0;
            [[maybe_unused]] const ssize_t r = ::read(wake_fd, &count, sizeof count);
          } else {
            onEvent(key, evs[k].events);
          }
        } catch (...) {
          cutById(key);  // (bad_alloc: the connection goes, the server stays)
        }
      }
      try {
        serveDirty();
        const Clock::time_point now = Clock::now();
        if (now >= next_tick) {
          timers(now);
          next_tick = now + std::chrono::milliseconds(kTickMs);
        }
      } catch (...) {
      }
    }
    shutdownAll();
  }

  ConnPtr find(ConnId id) {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = conns.find(id);
    return it == conns.end() ? nullptr : it->second;
  }

  void cutById(uint64_t key) {
    if (key == kListenKey || key == kWakeKey) return;
    if (const ConnPtr c = find(key)) cut(c);
  }

  void acceptAll() {
    for (;;) {
      const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) {
        if (errno == EINTR || errno == ECONNABORTED) continue;
        if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM) {
          // Out of descriptors: stop accepting for a moment rather than spin on the listener.
          epoll_ctl(epoll_fd, EPOLL_CTL_DEL, listen_fd, nullptr);
          accept_paused = true;
          accept_resume = Clock::now() + std::chrono::milliseconds(100);
        }
        return;
      }
      {
        const std::lock_guard<std::mutex> lock(mutex);
        ++stats.accepted;
        if (stats.connections >= limits.max_connections) {
          ++stats.refused_connections;
          ::close(fd);
          continue;
        }
      }
      const int one = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      auto c = std::make_shared<Conn>();
      c->fd = fd;
      c->phase = Phase::head;
      c->deadline = Clock::now() + seconds(limits.head_seconds);
      HeadLimits head;
      head.head_bytes = limits.head_bytes;
      head.line_bytes = std::min<size_t>(limits.head_bytes, 4096);
      c->parser = std::make_unique<HttpHeadParser>(head);
      {
        const std::lock_guard<std::mutex> lock(mutex);
        c->id = next_id++;
        conns.emplace(c->id, c);
        ++stats.connections;
      }
      epoll_event ev{};
      ev.events = EPOLLIN | EPOLLRDHUP;
      ev.data.u64 = c->id;
      c->interest = ev.events;
      if (epoll_ctl(epoll_fd, EPOLL_CTL_ADD, fd, &ev) != 0) cut(c);
    }
  }

  void onEvent(ConnId id, uint32_t events) {
    const ConnPtr c = find(id);
    if (!c || c->fd < 0) return;
    if ((events & (EPOLLIN | EPOLLRDHUP | EPOLLHUP | EPOLLERR)) != 0) {
      if (!readSome(c)) return;
    }
    if ((events & EPOLLOUT) != 0) {
      if (!flush(c)) return;
    }
    if ((events & (EPOLLERR | EPOLLHUP)) != 0) {
      cut(c);  // reset, or gone both ways
      return;
    }
    updateInterest(*c);
  }

  bool reading(const Conn& c) const {
    if (c.peer_eof) return false;
    if (c.phase != Phase::session && c.phase != Phase::closing) return true;
    return c.queued_messages.load() < limits.queued_messages;
  }

  // Reads what is there; false where the connection was cut.
  bool readSome(const ConnPtr& c) {
    for (int k = 0; k < kReadsPerEvent && reading(*c); ++k) {
      const ssize_t n = ::recv(c->fd, read_buffer.data(), read_buffer.size(), 0);
      if (n == 0) {
        if (c->phase == Phase::answering) {
          // A client that shut its side after the request still gets the answer.
          c->peer_eof = true;
          return true;
        }
        cut(c);  // the peer's end (or it vanished)
        return false;
      }
      if (n < 0) {
        if (errno == EINTR) continue;
        if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
        cut(c);
        return false;
      }
      const std::span<const uint8_t> bytes(read_buffer.data(), static_cast<size_t>(n));
      if (!received(c, bytes)) return false;
    }
    return true;
  }

  // What was read, by phase; false where the connection was cut.
  bool received(const ConnPtr& c, std::span<const uint8_t> bytes) {
    switch (c->phase) {
      case Phase::head: {
        size_t used = 0;
        const HttpHeadParser::State state = c->parser->feed(bytes, used);
        if (state == HttpHeadParser::State::error) {
          {
            const std::lock_guard<std::mutex> lock(mutex);
            ++stats.protocol_errors;
          }
          HttpAnswer a;
          a.status = c->parser->errorStatus();
          a.reason = a.status == 431   ? "Request Header Fields Too Large"
                     : a.status == 414 ? "URI Too Long"
                     : a.status == 413 ? "Content Too Large"
                     : a.status == 501 ? "Not Implemented"
                     : a.status == 505 ? "HTTP Version Not Supported"
                                       : "Bad Request";
          a.body = c->parser->error() + "\n";
          return answer(c, a);
        }
        if (state == HttpHeadParser::State::done) return onHead(c, bytes.subspan(used));
        return true;
      }
      case Phase::answering:
      case Phase::lingering:
        // What a client sends after its request (or after our close) is not read; a little is
        // let through so that the answer is not lost to a reset, more is cut.
        c->discarded += bytes.size();
        if (c->discarded > kMaxDiscardBytes) {
          cut(c);
          return false;
        }
        return true;
      case Phase::session:
      case Phase::closing:
        return onFrames(c, bytes) && flush(c);
    }
    return true;
  }

  bool onHead(const ConnPtr& c, std::span<const uint8_t> rest) {
    const HttpRequest request = c->parser->request();
    c->parser.reset();
    c->head_request = request.method == "HEAD";
    if (!request.upgrade) {
      HttpAnswer a;
      try {
        if (handlers.http) {
          a = handlers.http(request);
        } else {
          a.status = 404;
          a.reason = "Not Found";
          a.body = "not found\n";
        }
      } catch (...) {
        a = HttpAnswer{};
        a.status = 500;
        a.reason = "Internal Server Error";
        a.body = "the server failed\n";
      }
      return answer(c, a);
    }
    if (std::optional<HttpAnswer> refused = handshakeRefusal(request)) {
      {
        const std::lock_guard<std::mutex> lock(mutex);
        ++stats.protocol_errors;
      }
      return answer(c, *refused);
    }
    std::optional<HttpAnswer> refused;
    try {
      if (handlers.upgrade) refused = handlers.upgrade(request);
    } catch (...) {
      refused = HttpAnswer{};
      refused->status = 500;
      refused->reason = "Internal Server Error";
      refused->body = "the server failed\n";
    }
    if (refused) return answer(c, *refused);
    c->http_out =
        "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Accept: " +
        websocketAccept(request.ws_key) + "\r\n\r\n";
    c->http_off = 0;
    c->decoder = std::make_unique<WsDecoder>(limits.message_bytes);
    const Clock::time_point now = Clock::now();
    c->last_message = c->last_heard = c->last_ping = now;
    bool full = false;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      full = stats.sessions >= limits.max_sessions;
      if (full) {
        ++stats.refused_full;
      } else {
        ++stats.sessions;
        c->session = true;  // (send() reads it under the mutex)
      }
    }
    c->phase = Phase::session;
    if (full) {
      if (!handlers.full_text.empty()) queueFrame(*c, kWsText, handlers.full_text);
      queueClose(*c, kWsTryLater, "full");
    } else {
      enqueue(c, Task{Task::Kind::opened, 0, {}});
    }
    if (!rest.empty() && !onFrames(c, rest)) return false;
    return flush(c);
  }

  // Starts writing an HTTP answer; the connection then lingers and ends.
  bool answer(const ConnPtr& c, const HttpAnswer& a) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      ++stats.http;
    }
    c->parser.reset();
    c->http_out = answerHead(a);
    c->http_off = 0;
    if (!c->head_request) {
      if (a.shared_body) {
        c->body = a.shared_body;
      } else {
        c->http_out += a.body;
      }
    }
    c->body_off = 0;
    c->phase = Phase::answering;
    c->deadline = Clock::now() + seconds(limits.answer_seconds);
    return flush(c);
  }

  bool onFrames(const ConnPtr& c, std::span<const uint8_t> bytes) {
    ws_events.clear();
    c->decoder->feed(bytes, ws_events);
    const Clock::time_point now = Clock::now();
    for (WsEvent& e : ws_events) {
      switch (e.type) {
        case WsEvent::Type::message:
          c->last_heard = now;
          if (c->phase != Phase::session || !c->session) break;  // (closing: not read)
          c->last_message = now;
          c->queued_messages.fetch_add(1);
          enqueue(c, Task{Task::Kind::message, e.opcode, std::move(e.payload)});
          break;
        case WsEvent::Type::ping:
          c->last_heard = now;
          queueFrame(*c, kWsPong, e.payload);
          break;
        case WsEvent::Type::pong:
          c->last_heard = now;
          break;
        case WsEvent::Type::close:
          c->cut_when_written = true;
          queueClose(*c, e.code == kWsNoStatus ? uint16_t{kWsNormal} : e.code, "");
          break;
        case WsEvent::Type::error: {
          {
            const std::lock_guard<std::mutex> lock(mutex);
            ++(e.code == kWsTooBig ? stats.oversized : stats.protocol_errors);
          }
          // (no need to wait for the answer of a peer that broke the rules)
          c->cut_when_written = true;
          queueClose(*c, e.code, e.payload);
          break;
        }
      }
    }
    return true;
  }

  // Writes what it can; false where the connection was cut.
  bool flush(const ConnPtr& c) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      if (c->dropped) {
        lock.unlock();
        cut(c);  // over its send queue's cap: it does not keep up
        return false;
      }
    }
    for (;;) {
      const char* data = nullptr;
      size_t size = 0;
      int part = 0;  // 1: http_out, 2: body, 3: wbuf
      if (c->http_off < c->http_out.size()) {
        data = c->http_out.data() + c->http_off;
        size = c->http_out.size() - c->http_off;
        part = 1;
      } else if (c->body && c->body_off < c->body->size()) {
        data = c->body->data() + c->body_off;
        size = c->body->size() - c->body_off;
        part = 2;
      } else {
        if (c->woff == c->wbuf.size()) {
          const std::lock_guard<std::mutex> lock(mutex);
          c->wbuf.clear();
          c->woff = 0;
          c->wbuf.swap(c->queue);
        }
        if (c->woff == c->wbuf.size()) break;  // all written
        data = c->wbuf.data() + c->woff;
        size = c->wbuf.size() - c->woff;
        part = 3;
      }
      const ssize_t n = ::send(c->fd, data, size, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n < 0) {
        if (errno == EINTR) continue;
        if (errno == EAGAIN || errno == EWOULDBLOCK) {
          updateInterest(*c);
          return true;
        }
        cut(c);  // the peer went (EPIPE, ECONNRESET)
        return false;
      }
      const auto written = static_cast<size_t>(n);
      if (part == 1) {
        c->http_off += written;
      } else if (part == 2) {
        c->body_off += written;
      } else {
        c->woff += written;
        const std::lock_guard<std::mutex> lock(mutex);
        c->pending -= written;
        stats.queued_bytes -= written;
      }
    }
    // Everything written.
    if (c->phase == Phase::answering && c->peer_eof) {
      cut(c);  // answered, and the peer has said all it will
      return false;
    }
    if (c->phase == Phase::answering) {
      ::shutdown(c->fd, SHUT_WR);
      c->http_out.clear();
      c->http_out.shrink_to_fit();
      c->body.reset();
      c->phase = Phase::lingering;
      c->deadline = Clock::now() + seconds(limits.close_seconds);
    } else if (c->phase == Phase::closing && c->cut_when_written) {
      // Our close is out: the session ends now; the socket lingers so that the close frame
      // reaches the peer rather than a reset.
      ::shutdown(c->fd, SHUT_WR);
      endSession(c);
      c->decoder.reset();
      std::string().swap(c->wbuf);
      c->woff = 0;
      c->phase = Phase::lingering;
      c->deadline = Clock::now() + seconds(limits.close_seconds);
    }
    if (c->http_off == c->http_out.size() && !c->http_out.empty()) {
      c->http_out.clear();
      c->http_off = 0;
    }
    updateInterest(*c);
    return true;
  }

  void updateInterest(Conn& c) {
    if (c.fd < 0) return;
    bool unsent = c.http_off < c.http_out.size() || (c.body && c.body_off < c.body->size()) ||
                  c.woff < c.wbuf.size();
    if (!unsent) {
      const std::lock_guard<std::mutex> lock(mutex);
      unsent = !c.queue.empty();
    }
    uint32_t want = 0;
    // (while a busy session is not read, its half-close would wake epoll without end: not asked)
    if (reading(c)) want |= EPOLLIN | EPOLLRDHUP;
    if (unsent) want |= EPOLLOUT;
    if (want == c.interest) return;
    epoll_event ev{};
    ev.events = want;
    ev.data.u64 = c.id;
    if (epoll_ctl(epoll_fd, EPOLL_CTL_MOD, c.fd, &ev) == 0) c.interest = want;
  }

  // Closes the socket; a session's closed handler is queued.
  void cut(const ConnPtr& c) {
    if (c->fd < 0) return;
    epoll_ctl(epoll_fd, EPOLL_CTL_DEL, c->fd, nullptr);
    ::close(c->fd);
    c->fd = -1;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      c->gone = true;
      stats.queued_bytes -= c->pending;
      c->pending = 0;
      std::string().swap(c->queue);
      conns.erase(c->id);
      --stats.connections;
    }
    endSession(c);
    std::string().swap(c->wbuf);
    std::string().swap(c->http_out);
    c->body.reset();
    c->parser.reset();
    c->decoder.reset();
  }

  // A session's slot is freed and its closed handler queued (its last call); once.
  void endSession(const ConnPtr& c) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!c->session) return;
      c->session = false;
      --stats.sessions;
    }
    enqueue(c, Task{Task::Kind::closed, 0, {}});
  }

  // The connections other threads listed: queued frames, closes, drops, reading resumed.
  void serveDirty() {
    std::vector<ConnId> ids;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      ids.swap(dirty);
    }
    for (ConnId id : ids) {
      const ConnPtr c = find(id);
      if (!c) continue;
      bool dropped = false;
      bool close_queued = false;
      Clock::time_point close_at;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        c->dirty = false;
        dropped = c->dropped;
        close_queued = c->close_queued;
        close_at = c->close_at;
      }
      if (dropped) {
        cut(c);
        continue;
      }
      if (close_queued && c->phase == Phase::session) {
        c->phase = Phase::closing;
        c->deadline = close_at + seconds(limits.close_seconds);
      }
      if (reading(*c) && (c->interest & EPOLLIN) == 0) {
        // Reading resumes: what the kernel kept is read now (epoll would tell us too).
        if (!readSome(c)) continue;
      }
      if (flush(c)) updateInterest(*c);
    }
  }

  void timers(Clock::time_point now) {
    if (accept_paused && now >= accept_resume) {
      epoll_event ev{};
      ev.events = EPOLLIN;
      ev.data.u64 = kListenKey;
      if (epoll_ctl(epoll_fd, EPOLL_CTL_ADD, listen_fd, &ev) == 0) accept_paused = false;
    }
    std::vector<ConnPtr> all;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      all.reserve(conns.size());
      for (const auto& [id, c] : conns)
        all.push_back(c);
    }
    const auto idle = seconds(limits.idle_seconds);
    const auto ping = seconds(limits.ping_seconds);
    for (const ConnPtr& c : all) {
      switch (c->phase) {
        case Phase::head:
          if (now >= c->deadline) {
            {
              const std::lock_guard<std::mutex> lock(mutex);
              ++stats.dropped_head_timeout;
            }
            cut(c);
          }
          break;
        case Phase::answering:
        case Phase::lingering:
        case Phase::closing:
          if (now >= c->deadline) cut(c);
          break;
        case Phase::session:
          if (now - c->last_message >= idle) {
            if (!handlers.idle_text.empty()) queueFrame(*c, kWsText, handlers.idle_text);
            queueClose(*c, kWsNormal, "idle");
            flush(c);
          } else if (now - c->last_heard >= ping && now - c->last_ping >= ping) {
            c->last_ping = now;
            queueFrame(*c, kWsPing, "");
            flush(c);
          }
          break;
      }
    }
  }

  void shutdownAll() {
    std::vector<ConnPtr> all;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      for (const auto& [id, c] : conns)
        all.push_back(c);
    }
    for (const ConnPtr& c : all) {
      if (c->phase == Phase::session) {
        queueClose(*c, kWsGoingAway, "the server stops");
        if (!flush(c)) continue;
      }
      cut(c);
    }
  }
};

Transport::Transport(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Transport::~Transport() {
  impl_->stopping.store(true);
  impl_->wake();
  if (impl_->io.joinable()) impl_->io.join();
  {
    const std::lock_guard<std::mutex> lock(impl_->pool_mutex);
    impl_->pool_stop = true;
  }
  impl_->pool_cv.notify_all();
  for (std::thread& t : impl_->workers)
    t.join();
}

base::Result<std::unique_ptr<Transport>> Transport::start(const std::string& host, int port,
                                                          TransportLimits limits,
                                                          Handlers handlers) {
  const std::string where = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int e = getaddrinfo(host.c_str(), service.c_str(), &hints, &found); e != 0)
    return base::plainError("cannot listen on " + where + ": " + gai_strerror(e));
  auto impl = std::make_unique<Impl>();
  impl->limits = limits;
  impl->handlers = std::move(handlers);
  std::string failure = "no address";
  for (addrinfo* a = found; a != nullptr; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) {
      failure = std::strerror(errno);
      continue;
    }
    const int one = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, kListenBacklog) != 0) {
      failure = std::strerror(errno);
      ::close(fd);
      continue;
    }
    impl->listen_fd = fd;
    break;
  }
  freeaddrinfo(found);
  if (impl->listen_fd < 0) return base::plainError("cannot listen on " + where + ": " + failure);
  sockaddr_storage bound{};
  socklen_t bound_size = sizeof bound;
  getsockname(impl->listen_fd, reinterpret_cast<sockaddr*>(&bound), &bound_size);
  impl->port =
      ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<const sockaddr_in6*>(&bound)->sin6_port
                                        : reinterpret_cast<const sockaddr_in*>(&bound)->sin_port);
  impl->epoll_fd = epoll_create1(EPOLL_CLOEXEC);
  impl->wake_fd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (impl->epoll_fd < 0 || impl->wake_fd < 0)
    return base::plainError(std::string("cannot start the server: ") + std::strerror(errno));
  epoll_event ev{};
  ev.events = EPOLLIN;
  ev.data.u64 = kListenKey;
  epoll_ctl(impl->epoll_fd, EPOLL_CTL_ADD, impl->listen_fd, &ev);
  ev.data.u64 = kWakeKey;
  epoll_ctl(impl->epoll_fd, EPOLL_CTL_ADD, impl->wake_fd, &ev);

  const int workers = limits.workers > 0 ? limits.workers : std::max(1, limits.max_sessions);
  Impl* p = impl.get();
  try {
    for (int k = 0; k < workers; ++k)
      impl->workers.emplace_back([p] { p->work(); });
    impl->io = std::thread([p] { p->loop(); });
  } catch (const std::system_error& e) {
    {
      const std::lock_guard<std::mutex> lock(p->pool_mutex);
      p->pool_stop = true;
    }
    p->pool_cv.notify_all();
    for (std::thread& t : p->workers)
      t.join();
    return base::plainError(std::string("cannot start the server's threads: ") + e.what());
  }
  return std::unique_ptr<Transport>(new Transport(std::move(impl)));
}

bool Transport::send(ConnId id, int opcode, std::span<const uint8_t> bytes) {
  const std::string frame = frameOf(opcode, bytes);
  bool wake = false;
  bool ok = false;
  {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    const auto it = impl_->conns.find(id);
    if (it == impl_->conns.end()) return false;
    Conn& c = *it->second;
    if (c.close_queued || !c.session) return false;
    ok = impl_->queueLocked(c, frame);
    wake = impl_->markDirty(c);
  }
  if (wake) impl_->wake();
  return ok;
}

void Transport::close(ConnId id, uint16_t code, std::string_view why) {
  const std::string frame = frameOf(kWsClose, bytesOf(wsClosePayload(code, why)));
  bool wake = false;
  {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    const auto it = impl_->conns.find(id);
    if (it == impl_->conns.end()) return;
    Conn& c = *it->second;
    if (c.close_queued || c.gone) return;
    impl_->queueLocked(c, frame);
    c.close_queued = true;
    c.close_at = Clock::now();
    wake = impl_->markDirty(c);
  }
  if (wake) impl_->wake();
}

int Transport::port() const {
  return impl_->port;
}

Transport::Stats Transport::stats() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

}  // namespace toon::web
