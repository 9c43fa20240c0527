// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/web/server.h"

#include <civetweb.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>
#include <thread>
#include <tuple>

#include "page_files.h"
#include "toon/base/bounded_file.h"
#include "toon/base/json_string.h"
#include "toon/face/gltf_io.h"
#include "toon/face/rig.h"
#include "toon/speech/synthesizer.h"
#include "toon/web/protocol.h"
#include "toon/web/turn.h"

namespace toon::web {
namespace {

using Clock = std::chrono::steady_clock;

// The files a page, a face and a wasm module may reach (each read whole at start).
constexpr size_t kMaxServedFileBytes = 64u << 20;

struct File {
  std::string type;  // Content-Type
  std::string bytes;
};

// One WebSocket connection.
struct Connection {
  std::optional<Session> session;
  bool full = false;  // turned away: the server had max_sessions already
  double tokens = 0;  // the rate limit's bucket
  Clock::time_point refilled;
  Clock::time_point last;    // the last message (a pong aside); under Impl::mutex
  bool idle_closed = false;  // the watchdog closed it; under Impl::mutex
  mg_connection* conn = nullptr;
  int strikes = 0;
};

}  // namespace

struct Server::Impl {
  ServeOptions options;
  TalkSetup setup;
  std::map<std::string, File> files;  // URL path → what it serves; nothing else is served
  std::string csp;
  mg_context* ctx = nullptr;
  int port = 0;
  std::mutex mutex;  // stats, open and the connections' idle state
  ServerStats stats;
  std::set<Connection*> open;  // the sessions, for the watchdog
  std::condition_variable stop;
  bool stopping = false;
  std::thread watchdog;

  ~Impl() {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
    }
    stop.notify_all();
    if (watchdog.joinable()) watchdog.join();
    if (ctx != nullptr) mg_stop(ctx);
  }

  // Closes the sessions that sent nothing for idle_seconds (civetweb's own timeout only pings).
  void watch() {
    std::unique_lock<std::mutex> lock(mutex);
    const auto idle = std::chrono::duration<double>(options.limits.idle_seconds);
    while (!stop.wait_for(lock, std::chrono::milliseconds(200), [this] { return stopping; })) {
      const Clock::time_point now = Clock::now();
      for (Connection* c : open) {
        if (c->idle_closed || now - c->last < idle) continue;
        c->idle_closed = true;
        const std::string why = errorMessage(
            "closed after " + std::to_string(static_cast<int>(options.limits.idle_seconds)) +
            " s without a line");
        mg_websocket_write(c->conn, MG_WEBSOCKET_OPCODE_TEXT, why.data(), why.size());
        const char close[] = {0x03, static_cast<char>(0xe8), 'i', 'd', 'l', 'e'};  // 1000 "idle"
        mg_websocket_write(c->conn, MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE, close, sizeof close);
      }
    }
  }

  bool hostAccepted(const mg_connection* conn) const {
    if (options.host != "127.0.0.1") return true;
    // A page from another site reaching this one through DNS rebinding names its own host.
    const char* host = mg_get_header(conn, "Host");
    if (host == nullptr) return false;
    std::string_view h = host;
    if (const size_t colon = h.rfind(':'); colon != std::string_view::npos) {
      if (h.substr(colon + 1) != std::to_string(port)) return false;
      h = h.substr(0, colon);
    }
    return h == "127.0.0.1" || h == "localhost";
  }
};

namespace {

std::span<const uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

bool sendWs(mg_connection* conn, int opcode, std::span<const uint8_t> bytes) {
  return mg_websocket_write(conn, opcode, reinterpret_cast<const char*>(bytes.data()),
                            bytes.size()) > 0;
}

void closeWs(mg_connection* conn, uint16_t code, std::string_view why) {
  std::string payload;
  payload += static_cast<char>(code >> 8);
  payload += static_cast<char>(code & 0xff);
  payload += why.substr(0, 120);
  mg_websocket_write(conn, MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE, payload.data(), payload.size());
}

int answer(mg_connection* conn, int status, const char* reason, const std::string& type,
           const std::string& body, const Server::Impl& impl, bool head) {
  mg_printf(conn,
            "HTTP/1.1 %d %s\r\nContent-Type: %s\r\nContent-Length: %zu\r\n"
            "Content-Security-Policy: %s\r\nX-Content-Type-Options: nosniff\r\n"
            "Referrer-Policy: no-referrer\r\nCross-Origin-Opener-Policy: same-origin\r\n"
            "Cache-Control: no-store\r\nConnection: close\r\n\r\n",
            status, reason, type.c_str(), body.size(), impl.csp.c_str());
  if (!head) mg_write(conn, body.data(), body.size());
  return status;
}

int onHttp(mg_connection* conn, void* data) {
  auto& impl = *static_cast<Server::Impl*>(data);
  {
    const std::lock_guard<std::mutex> lock(impl.mutex);
    ++impl.stats.http;
  }
  const mg_request_info* ri = mg_get_request_info(conn);
  const std::string method = ri->request_method != nullptr ? ri->request_method : "";
  const bool head = method == "HEAD";
  if (method != "GET" && !head)
    return answer(conn, 405, "Method Not Allowed", "text/plain", "GET only\n", impl, false);
  if (!impl.hostAccepted(conn))
    return answer(conn, 403, "Forbidden", "text/plain", "unexpected Host\n", impl, head);
  const char* uri = ri->local_uri_raw != nullptr ? ri->local_uri_raw : ri->local_uri;
  const auto it = impl.files.find(uri != nullptr ? uri : "");
  if (it == impl.files.end())
    return answer(conn, 404, "Not Found", "text/plain", "not found\n", impl, head);
  return answer(conn, 200, "OK", it->second.type, it->second.bytes, impl, head);
}

int onWsConnect(const mg_connection* conn, void* data) {
  auto& impl = *static_cast<Server::Impl*>(data);
  if (!impl.hostAccepted(conn)) return 1;
  // A page of another site may not talk to the face (cross-site WebSocket hijacking).
  if (const char* origin = mg_get_header(conn, "Origin"); origin != nullptr) {
    const char* host = mg_get_header(conn, "Host");
    if (host == nullptr || std::string(origin) != std::string("http://") + host) return 1;
  }
  auto* c = new Connection();
  c->refilled = c->last = Clock::now();
  c->tokens = impl.options.limits.burst;
  {
    const std::lock_guard<std::mutex> lock(impl.mutex);
    if (impl.stats.sessions_now >= impl.options.limits.max_sessions) {
      c->full = true;
      ++impl.stats.refused;
    } else {
      ++impl.stats.sessions_now;
      ++impl.stats.sessions;
    }
  }
  if (!c->full) {
    // (the responder's URL was checked when the server started: this does not fail)
    if (auto s = openSession(impl.setup)) c->session.emplace(std::move(s.value()));
  }
  mg_set_user_connection_data(conn, c);
  c->conn = const_cast<mg_connection*>(conn);  // civetweb's connect handler sees it const
  return 0;
}

std::string helloMessage(const Server::Impl& impl) {
  std::string quant = "[";
  for (const fap::FapInfo& f : fap::fapTable())
    quant += std::to_string(std::max<int>(f.quant_step, 1)) + (f.fap == fap::Fap{68} ? "]" : ",");
  const Limits& l = impl.options.limits;
  char limits[256];
  std::snprintf(limits, sizeof limits,
                "{\"line_bytes\":%zu,\"lines_per_second\":%.2f,\"burst\":%d,\"idle_seconds\":%.0f,"
                "\"reply_bytes\":%zu,\"speech_seconds\":%.0f}",
                l.line_bytes, l.lines_per_second, l.burst, l.idle_seconds, l.reply_bytes,
                l.speech_seconds);
  const std::optional<std::string> name = impl.setup.bot->bot.property("name");
  return "{\"type\":\"hello\",\"protocol\":" + std::to_string(kProtocolVersion) +
         ",\"bot\":" + base::jsonString(name.value_or("bot")) +
         ",\"face\":\"/face.glb\",\"fps\":" + std::to_string(static_cast<int>(impl.setup.fps)) +
         ",\"sample_rate\":" + std::to_string(speech::kSampleRate) + ",\"quant\":" + quant +
         ",\"limits\":" + limits + "}";
}

void onWsReady(mg_connection* conn, void* data) {
  auto& impl = *static_cast<Server::Impl*>(data);
  auto* c = static_cast<Connection*>(mg_get_user_connection_data(conn));
  if (c == nullptr) return;
  if (c->full || !c->session) {
    sendWs(conn, 1,
           bytesOf(errorMessage("the server is full (" +
                                std::to_string(impl.options.limits.max_sessions) +
                                " sessions): try again later")));
    closeWs(conn, 1013, "full");
    return;
  }
  sendWs(conn, 1, bytesOf(helloMessage(impl)));
  const std::lock_guard<std::mutex> lock(impl.mutex);
  c->last = Clock::now();
  impl.open.insert(c);
}

// Takes one token from the connection's bucket, refilled at lines_per_second up to burst.
bool withinRate(Connection& c, const Limits& limits) {
  const Clock::time_point now = Clock::now();
  c.tokens = std::min<double>(
      limits.burst,
      c.tokens + std::chrono::duration<double>(now - c.refilled).count() * limits.lines_per_second);
  c.refilled = now;
  if (c.tokens < 1.0) return false;
  c.tokens -= 1.0;
  return true;
}

int onWsData(mg_connection* conn, int bits, char* payload, size_t size, void* data) {
  auto& impl = *static_cast<Server::Impl*>(data);
  auto* c = static_cast<Connection*>(mg_get_user_connection_data(conn));
  const int opcode = bits & 0x0f;
  if (c == nullptr || !c->session || opcode == MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE) return 0;
  const Limits& limits = impl.options.limits;
  if (opcode == MG_WEBSOCKET_OPCODE_PONG) return 1;
  if (opcode == MG_WEBSOCKET_OPCODE_PING) return 1;
  {
    const std::lock_guard<std::mutex> lock(impl.mutex);
    if (c->idle_closed) return 0;  // told it was closed: nothing more is answered
    c->last = Clock::now();
  }
  const auto refuse = [&](const std::string& why) {
    {
      const std::lock_guard<std::mutex> lock(impl.mutex);
      ++impl.stats.errors;
    }
    sendWs(conn, 1, bytesOf(errorMessage(why)));
    if (++c->strikes < limits.strikes) return 1;
    closeWs(conn, 1008, "too many refused messages");
    return 0;
  };
  if (size > limits.message_bytes) {
    sendWs(conn, 1,
           bytesOf(errorMessage("a message of " + std::to_string(size) + " bytes; at most " +
                                std::to_string(limits.message_bytes))));
    closeWs(conn, 1009, "message too big");
    return 0;
  }
  // A fragment: FIN clear (0x80), or a continuation.
  const int fragmented = (bits & 0x80) == 0 || opcode == 0 ? 0 : opcode;
  std::string error;
  const std::optional<std::string> line =
      acceptedLine(fragmented, std::string_view(payload, size), limits.line_bytes, error);
  if (!line) return refuse(error);
  if (!withinRate(*c, limits)) {
    char why[96];
    std::snprintf(why, sizeof why, "too many lines: at most %.1f a second",
                  limits.lines_per_second);
    return refuse(why);
  }
  // The turn runs on a thread of its own while this one waits: civetweb's worker threads have
  // small stacks, and a reply's evaluation recurses (srai, up to Limits::srai_depth) — under ASan
  // one deep reply overflowed a worker's stack. A new thread has the process's default (8 MiB).
  TurnFigures f;
  try {
    std::thread turn([&] {
      f = streamTurn(impl.setup, *c->session, *line,
                     [conn](int op, std::span<const uint8_t> b) { return sendWs(conn, op, b); });
    });
    turn.join();
  } catch (const std::system_error&) {
    return refuse("the server cannot start a turn now (no threads left); try again");
  }
  const std::lock_guard<std::mutex> lock(impl.mutex);
  if (f.delivered) ++impl.stats.turns;
  impl.stats.fap_bytes += f.fap_bytes;
  impl.stats.audio_bytes += f.audio_bytes;
  return f.delivered ? 1 : 0;
}

void onWsClose(const mg_connection* conn, void* data) {
  auto& impl = *static_cast<Server::Impl*>(data);
  auto* c = static_cast<Connection*>(mg_get_user_connection_data(conn));
  if (c == nullptr) return;
  {
    const std::lock_guard<std::mutex> lock(impl.mutex);
    impl.open.erase(c);
    if (!c->full) --impl.stats.sessions_now;
  }
  mg_set_user_connection_data(conn, nullptr);
  delete c;
}

int quietLog(const mg_connection*, const char*) {
  return 1;  // civetweb's own log lines (a client that went away) are not the user's business
}

base::Result<File> fileAt(const std::string& path, std::string type) {
  auto bytes = base::readFileBounded(path, kMaxServedFileBytes);
  if (!bytes) return bytes.error();
  return File{std::move(type), std::move(bytes.value())};
}

}  // namespace

Server::Server(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Server::~Server() = default;

base::Result<std::unique_ptr<Server>> Server::start(const ServeOptions& options,
                                                    std::vector<std::string>& notices) {
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  if (options.page && !pageBuilt()) {
    return base::plainError(
        "the page's script was not bundled: run `npm ci` in engine/web/page and build again "
        "(tools/test does both)");
  }
  const std::string wasm_js = options.wasm_dir + "/toonface_face.js";
  const std::string wasm = options.wasm_dir + "/toonface_face.wasm";
  std::error_code ec;
  if (options.page && (!std::filesystem::is_regular_file(wasm_js, ec) ||
                       !std::filesystem::is_regular_file(wasm, ec))) {
    return base::Error{wasm, 0, 0,
                       "the WebAssembly module is not built: run `" + options.wasm_build + "`"};
  }
  // The face is served as it is and deformed in the page: it must load and rig here first.
  auto face = face::loadFace(options.face);
  if (!face) return face.error();
  if (auto rig = face::buildRig(face.value()); !rig) return rig.error();
  auto sets = fap::readExpressionSets(options.sets);
  if (!sets) return sets.error();
  TalkSetup& setup = impl->setup;
  setup.sets = sets.value();
  dialog::Options bot_options;
  bot_options.seed = options.seed;  // no learnf folder: <learnf> is refused; <system> always is
  auto bot = talk::loadBot(options.bot, bot_options, notices);
  if (!bot) return bot.error();
  setup.bot = std::move(bot.value());
  setup.responder = options.responder;
  if (auto r = talk::makeResponder(setup.responder, setup.bot); !r) return r.error();
  setup.voice = talk::EspeakVoice(options.voice);
  setup.fps = options.fps;
  setup.articulation = options.articulation;
  setup.turn.intensity = options.intensity;
  setup.turn.reply_bytes = options.limits.reply_bytes;
  setup.turn.speech_seconds = options.limits.speech_seconds;

  if (options.page) {
    impl->files["/"] = File{"text/html; charset=utf-8", pageHtml()};
    impl->files["/app.js"] = File{"text/javascript; charset=utf-8", pageScript()};
    impl->files["/app.css"] = File{"text/css; charset=utf-8", pageStyle()};
    const std::tuple<const char*, std::string, const char*> served[] = {
        {"/face.glb", options.face, "model/gltf-binary"},
        {"/wasm/toonface_face.js", wasm_js, "text/javascript; charset=utf-8"},
        {"/wasm/toonface_face.wasm", wasm, "application/wasm"}};
    for (const auto& [url, path, type] : served) {
      auto f = fileAt(path, type);
      if (!f) return f.error();
      impl->files[url] = std::move(f.value());
    }
  }

  mg_init_library(0);
  const std::string ports = options.host + ":" + std::to_string(options.port);
  const Limits& l = options.limits;
  const std::string threads = std::to_string(l.max_sessions + 8);
  // A quiet connection is pinged this often; its pong tells whether it has been idle too long.
  const std::string ping_ms =
      std::to_string(static_cast<int64_t>(std::clamp(l.idle_seconds / 4, 0.5, 30.0) * 1000));
  const std::string request_ms = std::to_string(static_cast<int64_t>(l.request_seconds * 1000));
  const std::string request_bytes = std::to_string(l.message_bytes + 4096);
  const char* config[] = {"listening_ports",
                          ports.c_str(),
                          "num_threads",
                          threads.c_str(),
                          "websocket_timeout_ms",
                          ping_ms.c_str(),
                          "enable_websocket_ping_pong",
                          "yes",
                          "request_timeout_ms",
                          request_ms.c_str(),
                          "max_request_size",
                          request_bytes.c_str(),
                          "enable_keep_alive",
                          "no",
                          "enable_directory_listing",
                          "no",
                          "tcp_nodelay",
                          "1",
                          nullptr};
  mg_callbacks callbacks{};
  callbacks.log_message = quietLog;
  mg_init_data init{&callbacks, impl.get(), config};
  char error_text[256] = "";
  unsigned error_code = 0;
  mg_error_data error{&error_code, error_text, sizeof error_text};
  impl->ctx = mg_start2(&init, &error);
  if (impl->ctx == nullptr) {
    return base::plainError("cannot listen on " + ports + ": " +
                            (error_text[0] != '\0' ? error_text : "civetweb failed to start"));
  }
  mg_server_port port{};
  if (mg_get_server_ports(impl->ctx, 1, &port) < 1) return base::plainError("no port to listen on");
  impl->port = port.port;
  impl->csp =
      "default-src 'none'; script-src 'self' 'wasm-unsafe-eval'; connect-src 'self'; "
      "img-src 'self' blob: data:; style-src 'self'; media-src 'self' blob:; base-uri 'none'; "
      "form-action 'none'; frame-ancestors 'none'";
  impl->watchdog = std::thread([p = impl.get()] { p->watch(); });
  mg_set_request_handler(impl->ctx, "/", onHttp, impl.get());
  mg_set_websocket_handler(impl->ctx, "/ws", onWsConnect, onWsReady, onWsData, onWsClose,
                           impl.get());
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

std::string Server::url() const {
  return "http://" + impl_->options.host + ":" + std::to_string(impl_->port) + "/";
}

int Server::port() const {
  return impl_->port;
}

ServerStats Server::stats() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

}  // namespace toon::web
