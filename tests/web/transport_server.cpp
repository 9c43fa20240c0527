// toon_transport_server: serve's Transport with a stand-in for the turn, speaking serve's protocol
// (protocol.h, docs/web.md) so that tests/web/hostile.py can attack the transport before serve is
// ported onto it. A line gets a reply, 40 audio chunks (7.4 s of 22050 Hz audio, 328 KB) each
// followed by a FAP message, and an end — made and sent while one process-wide "voice" lock is
// held, as espeak-ng's callback does in serve today (sending never blocks here, so a client that
// never reads stalls no one: it is dropped once 4 MiB pile up). Prints its URL, then serves until
// SIGTERM or SIGINT.
//   toon_transport_server [--port N] [--max-sessions N] [--idle S] [--close S] [--head S]
// SPDX-License-Identifier: GPL-3.0-or-later
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "toon/web/protocol.h"
#include "transport.h"
#include "ws_frame.h"

namespace {

using toon::web::ConnId;
using toon::web::Transport;

constexpr uint32_t kChunks = 40;  // a turn's audio chunks of 4096 samples: 7.4 s, 328 KB

std::span<const uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

}  // namespace

int main(int argc, char** argv) {
  toon::web::TransportLimits limits;
  int port = 0;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string name = argv[k];
    const double v = std::atof(argv[k + 1]);
    if (name == "--port")
      port = static_cast<int>(v);
    else if (name == "--max-sessions")
      limits.max_sessions = static_cast<int>(v);
    else if (name == "--idle")
      limits.idle_seconds = v;
    else if (name == "--close")
      limits.close_seconds = v;
    else if (name == "--head")
      limits.head_seconds = v;
    else {
      std::fprintf(stderr, "toon_transport_server: unknown option %s\n", argv[k]);
      return 2;
    }
  }
  limits.ping_seconds = std::min(limits.ping_seconds, limits.idle_seconds / 4);
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGTERM);
  sigaddset(&stop, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);  // (every thread started below inherits it)

  std::mutex voice;                    // the stand-in for the process-wide synthesizer lock
  std::atomic<Transport*> t{nullptr};  // (set once it listens, before any client knows the port)
  Transport::Handlers h;
  h.http = [](const toon::web::HttpRequest& r) {
    toon::web::HttpAnswer a;
    if (r.method != "GET" && r.method != "HEAD") {
      a.status = 405;
      a.reason = "Method Not Allowed";
      a.body = "GET only\n";
    } else if (r.target == "/") {
      a.type = "text/html; charset=utf-8";
      a.body = "<!doctype html><title>transport</title>\n";
    } else {
      a.status = 404;
      a.reason = "Not Found";
      a.body = "not found\n";
    }
    return a;
  };
  h.upgrade = [](const toon::web::HttpRequest& r) -> std::optional<toon::web::HttpAnswer> {
    if (r.target == "/ws") return std::nullopt;
    toon::web::HttpAnswer a;
    a.status = 404;
    a.reason = "Not Found";
    return a;
  };
  const std::string hello =
      "{\"type\":\"hello\",\"protocol\":1,\"bot\":\"stand-in\",\"fps\":25,\"sample_rate\":22050,"
      "\"limits\":{\"line_bytes\":500,\"lines_per_second\":100,\"burst\":100,\"idle_seconds\":" +
      std::to_string(static_cast<int>(limits.idle_seconds)) + "}}";
  h.opened = [&](ConnId id) { t.load()->send(id, toon::web::kWsText, bytesOf(hello)); };
  std::atomic<uint16_t> turns{0};
  h.message = [&](ConnId id, int opcode, std::string_view payload) {
    std::string error;
    const auto line = toon::web::acceptedLine(opcode, payload, 500, error);
    if (!line) {
      t.load()->send(id, toon::web::kWsText, bytesOf(toon::web::errorMessage(error)));
      return;
    }
    const uint16_t turn = ++turns;
    const std::string reply =
        "{\"type\":\"reply\",\"turn\":" + std::to_string(turn) + ",\"text\":\"I heard you.\"}";
    if (!t.load()->send(id, toon::web::kWsText, bytesOf(reply))) return;
    const std::lock_guard<std::mutex> lock(voice);
    std::vector<int16_t> pcm(4096, 0);
    std::array<int32_t, toon::fap::kFapCount> previous{};
    std::vector<std::array<int32_t, toon::fap::kFapCount>> frame(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // "synthesis"
    for (uint32_t k = 0; k < kChunks; ++k) {
      std::vector<uint8_t> audio;
      toon::web::appendAudio(audio, turn, k * 4096, pcm);
      std::vector<uint8_t> faps;
      frame[0][10] = static_cast<int32_t>(k);
      toon::web::appendFaps(faps, turn, k, frame, previous);
      if (!t.load()->send(id, toon::web::kWsBinary, audio) ||
          !t.load()->send(id, toon::web::kWsBinary, faps))
        return;  // gone, or dropped for not reading
    }
    const std::string end = "{\"type\":\"end\",\"turn\":" + std::to_string(turn) +
                            ",\"samples\":" + std::to_string(kChunks * 4096) +
                            ",\"frames\":" + std::to_string(kChunks) + "}";
    t.load()->send(id, toon::web::kWsText, bytesOf(end));
  };
  h.full_text = toon::web::errorMessage(
      "the server is full (" + std::to_string(limits.max_sessions) + " sessions): try again later");
  h.idle_text = toon::web::errorMessage("closed after " +
                                        std::to_string(static_cast<int>(limits.idle_seconds)) +
                                        " s without a line");
  auto started = Transport::start("127.0.0.1", port, limits, std::move(h));
  if (!started) {
    std::fprintf(stderr, "toon_transport_server: %s\n", started.error().text().c_str());
    return 1;
  }
  t = started.value().get();
  std::printf("http://127.0.0.1:%d/\n", started.value()->port());
  std::fflush(stdout);
  int signal = 0;
  sigwait(&stop, &signal);
  started.value().reset();
  return 0;
}
