// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/web/server.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>
#include <tuple>

#include "page_files.h"
#include "toon/base/bounded_file.h"
#include "toon/base/json_string.h"
#include "toon/face/gltf_io.h"
#include "toon/face/rig.h"
#include "toon/speech/synthesizer.h"
#include "toon/web/protocol.h"
#include "toon/web/turn.h"
#include "transport.h"
#include "ws_frame.h"

namespace toon::web {
namespace {

using Clock = std::chrono::steady_clock;

// The files a page, a face and a wasm module may reach (each read whole at start).
constexpr size_t kMaxServedFileBytes = 64u << 20;

struct File {
  std::string type;  // Content-Type
  std::shared_ptr<const std::string> bytes;
};

// One WebSocket session: touched only by the handlers of its own id, which never run two at once.
struct Connection {
  Session session;
  double tokens = 0;  // the rate limit's bucket
  Clock::time_point refilled;
  int strikes = 0;
};

}  // namespace

struct Server::Impl {
  ServeOptions options;
  TalkSetup setup;
  std::map<std::string, File> files;  // URL path → what it serves; nothing else is served
  std::string csp;
  int port = 0;
  mutable std::mutex mutex;  // stats and the connections' map
  ServerStats stats;
  std::map<ConnId, std::unique_ptr<Connection>> connections;
  // Last, so that it stops first: its threads call the handlers, which reach everything above.
  std::unique_ptr<Transport> transport;
  std::atomic<bool> ready{false};  // transport and port are set: sessions may open

  bool hostAccepted(const HttpRequest& request) const {
    if (options.host != "127.0.0.1") return true;
    // A page from another site reaching this one through DNS rebinding names its own host.
    if (request.host.empty()) return false;
    std::string_view h = request.host;
    if (const size_t colon = h.rfind(':'); colon != std::string_view::npos) {
      if (h.substr(colon + 1) != std::to_string(port)) return false;
      h = h.substr(0, colon);
    }
    return h == "127.0.0.1" || h == "localhost";
  }

  Connection* connection(ConnId id) {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = connections.find(id);
    return it == connections.end() ? nullptr : it->second.get();
  }
};

namespace {

std::span<const uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

HttpAnswer answer(int status, std::string reason, std::string type, std::string body,
                  const Server::Impl& impl) {
  HttpAnswer a;
  a.status = status;
  a.reason = std::move(reason);
  a.type = std::move(type);
  a.body = std::move(body);
  a.headers = {{"Content-Security-Policy", impl.csp},
               {"X-Content-Type-Options", "nosniff"},
               {"Referrer-Policy", "no-referrer"},
               {"Cross-Origin-Opener-Policy", "same-origin"},
               {"Cache-Control", "no-store"}};
  return a;
}

// The request target's path: the part before a query.
std::string_view pathOf(std::string_view target) {
  return target.substr(0, target.find('?'));
}

HttpAnswer onHttp(Server::Impl& impl, const HttpRequest& request) {
  {
    const std::lock_guard<std::mutex> lock(impl.mutex);
    ++impl.stats.http;
  }
  if (request.method != "GET" && request.method != "HEAD")
    return answer(405, "Method Not Allowed", "text/plain", "GET only\n", impl);
  if (!impl.hostAccepted(request))
    return answer(403, "Forbidden", "text/plain", "unexpected Host\n", impl);
  const auto it = impl.files.find(std::string(pathOf(request.target)));
  if (it == impl.files.end()) return answer(404, "Not Found", "text/plain", "not found\n", impl);
  HttpAnswer a = answer(200, "OK", it->second.type, "", impl);
  a.shared_body = it->second.bytes;
  return a;
}

std::optional<HttpAnswer> onUpgrade(Server::Impl& impl, const HttpRequest& request) {
  if (!impl.ready) return answer(503, "Service Unavailable", "text/plain", "starting\n", impl);
  if (pathOf(request.target) != "/ws")
    return answer(404, "Not Found", "text/plain", "not found\n", impl);
  if (!impl.hostAccepted(request))
    return answer(403, "Forbidden", "text/plain", "unexpected Host\n", impl);
  // A page of another site may not talk to the face (cross-site WebSocket hijacking).
  if (!request.origin.empty() && request.origin != "http://" + request.host)
    return answer(403, "Forbidden", "text/plain", "another site's page\n", impl);
  return std::nullopt;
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

void onOpened(Server::Impl& impl, ConnId id) {
  // (the responder's URL was checked when the server started: this does not fail)
  auto session = openSession(impl.setup);
  if (!session) {
    impl.transport->close(id, 1011, "no session");
    return;
  }
  auto c = std::make_unique<Connection>(Connection{
      std::move(session.value()), static_cast<double>(impl.options.limits.burst), Clock::now(), 0});
  {
    const std::lock_guard<std::mutex> lock(impl.mutex);
    impl.connections.emplace(id, std::move(c));
    ++impl.stats.sessions_now;
    ++impl.stats.sessions;
  }
  impl.transport->send(id, kWsText, bytesOf(helloMessage(impl)));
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

void onMessage(Server::Impl& impl, ConnId id, int opcode, std::string_view payload) {
  Connection* c = impl.connection(id);
  if (c == nullptr) return;
  const Limits& limits = impl.options.limits;
  Transport& t = *impl.transport;
  const auto refuse = [&](const std::string& why) {
    {
      const std::lock_guard<std::mutex> lock(impl.mutex);
      ++impl.stats.errors;
    }
    t.send(id, kWsText, bytesOf(errorMessage(why)));
    if (++c->strikes >= limits.strikes) t.close(id, 1008, "too many refused messages");
  };
  std::string error;
  const std::optional<std::string> line = acceptedLine(opcode, payload, limits.line_bytes, error);
  if (!line) return refuse(error);
  if (!withinRate(*c, limits)) {
    char why[96];
    std::snprintf(why, sizeof why, "too many lines: at most %.1f a second",
                  limits.lines_per_second);
    return refuse(why);
  }
  // The turn runs here, on the transport's worker (a thread of its own with the default 8 MiB
  // stack: a reply's evaluation recurses, up to dialog::Limits::srai_depth). Its messages are
  // queued, never written under the voice's lock: a client that does not read is dropped by the
  // transport (its send queue's bound) and the turn stops, others go on.
  const TurnFigures f =
      streamTurn(impl.setup, c->session, *line,
                 [&t, id](int op, std::span<const uint8_t> b) { return t.send(id, op, b); });
  const std::lock_guard<std::mutex> lock(impl.mutex);
  if (f.delivered) ++impl.stats.turns;
  impl.stats.fap_bytes += f.fap_bytes;
  impl.stats.audio_bytes += f.audio_bytes;
}

void onClosed(Server::Impl& impl, ConnId id) {
  std::unique_ptr<Connection> gone;  // (its conversation forgets what it taught the bot)
  const std::lock_guard<std::mutex> lock(impl.mutex);
  const auto it = impl.connections.find(id);
  if (it == impl.connections.end()) return;
  gone = std::move(it->second);
  impl.connections.erase(it);
  --impl.stats.sessions_now;
}

base::Result<File> fileAt(const std::string& path, std::string type) {
  auto bytes = base::readFileBounded(path, kMaxServedFileBytes);
  if (!bytes) return bytes.error();
  return File{std::move(type), std::make_shared<const std::string>(std::move(bytes.value()))};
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

  impl->csp =
      "default-src 'none'; script-src 'self' 'wasm-unsafe-eval'; connect-src 'self'; "
      "img-src 'self' blob: data:; style-src 'self'; media-src 'self' blob:; base-uri 'none'; "
      "form-action 'none'; frame-ancestors 'none'";
  if (options.page) {
    const auto text = [](std::string bytes) {
      return std::make_shared<const std::string>(std::move(bytes));
    };
    impl->files["/"] = File{"text/html; charset=utf-8", text(pageHtml())};
    impl->files["/app.js"] = File{"text/javascript; charset=utf-8", text(pageScript())};
    impl->files["/app.css"] = File{"text/css; charset=utf-8", text(pageStyle())};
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

  const Limits& l = options.limits;
  TransportLimits tl;
  tl.max_sessions = l.max_sessions;
  tl.max_connections = std::max(512, 2 * l.max_sessions + 64);
  tl.workers = l.max_sessions;
  tl.message_bytes = l.message_bytes;
  tl.head_bytes = l.message_bytes + 4096;
  tl.head_seconds = l.request_seconds;
  tl.idle_seconds = l.idle_seconds;
  // A quiet session is pinged this often, so that a peer that vanished is found.
  tl.ping_seconds = std::clamp(l.idle_seconds / 4, 0.5, 30.0);
  Transport::Handlers h;
  Impl* p = impl.get();
  h.http = [p](const HttpRequest& r) { return onHttp(*p, r); };
  h.upgrade = [p](const HttpRequest& r) { return onUpgrade(*p, r); };
  h.opened = [p](ConnId id) { onOpened(*p, id); };
  h.message = [p](ConnId id, int opcode, std::string_view payload) {
    onMessage(*p, id, opcode, payload);
  };
  h.closed = [p](ConnId id) { onClosed(*p, id); };
  h.full_text = errorMessage("the server is full (" + std::to_string(l.max_sessions) +
                             " sessions): try again later");
  h.idle_text = errorMessage("closed after " + std::to_string(static_cast<int>(l.idle_seconds)) +
                             " s without a line");
  // The port is known once it listens: until then (and the transport is kept) sessions wait.
  auto transport = Transport::start(options.host, options.port, tl, std::move(h));
  if (!transport) return transport.error();
  impl->port = transport.value()->port();
  impl->transport = std::move(transport.value());
  impl->ready = true;
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

std::string Server::url() const {
  return "http://" + impl_->options.host + ":" + std::to_string(impl_->port) + "/";
}

int Server::port() const {
  return impl_->port;
}

ServerStats Server::stats() const {
  const Transport::Stats t = impl_->transport->stats();
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  ServerStats s = impl_->stats;
  s.refused = t.refused_full;
  return s;
}

}  // namespace toon::web
