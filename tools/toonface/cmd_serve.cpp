// toonface serve: chat with the face in a web page — the HTTP + WebSocket server of toon::web.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "command.h"
#include "data_dir.h"
#include "toon/web/server.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface serve [--host 127.0.0.1] [--port 8080] [--face F] [--sets DIR] [--bot DIR]\n"
    "                 [--voice V] [--seed N] [--max-sessions N] [--idle SECONDS]\n"
    "                 [--rate LINES_PER_SECOND] [--responder URL [--model NAME]]\n"
    "      chat with the face in a web page: serves the page, the face and its WebAssembly\n"
    "      deformation, and streams every turn (the reply's text and mood, its audio and its\n"
    "      FAP frames) over a WebSocket; each browser tab is its own conversation with the bot.\n"
    "      --face is a .glb or a bundled face's name (pip, olli, bo).\n"
    "      Prints the URL to open; Ctrl-C ends. Listens on 127.0.0.1 (this machine only) unless\n"
    "      --host says otherwise (0.0.0.0: every interface); --port 0 takes a free port.\n"
    "      --max-sessions (32), --idle (300 s without a line closes a session) and --rate (2\n"
    "      lines a second, bursts of 4) bound what users can make it do. --responder: an\n"
    "      OpenAI-compatible chat-completions endpoint (http://host:port) that answers every\n"
    "      session, streamed, with the bot as its fallback (as chat's); --model its \"model\".\n"
    "      The WebAssembly module is built by `" TOON_WASM_BUILD "` (tools/test does it).\n";

std::atomic<bool> g_stop{false};

void onSignal(int) {
  g_stop = true;
}

int run(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kHelp.data(), 1, kHelp.size(), stdout);
    return 0;
  }
  web::ServeOptions o;
  o.host = args.option("--host").value_or("127.0.0.1");
  const std::optional<int64_t> port = args.integer("--port", 0, 65535, 8080);
  o.face = facePathOf(args.option("--face").value_or(bundledFacePaths().front()));
  o.sets = args.option("--sets").value_or(bundledSetsPath(o.face));
  o.bot = args.option("--bot").value_or(bundledBotPath());
  o.voice.voice = args.option("--voice").value_or("en-us");
  o.responder.url = args.option("--responder").value_or("");
  o.responder.model = args.option("--model").value_or("");
  const std::optional<int64_t> seed = args.integer("--seed", 0, UINT32_MAX, 0);
  const std::optional<int64_t> sessions = args.integer("--max-sessions", 1, 1000, 32);
  const std::optional<double> idle = args.number("--idle", 1, 86400, 300);
  const std::optional<double> rate = args.number("--rate", 0.1, 100, 2);
  if (!args.finish()) return 2;
  if (!o.responder.model.empty() && o.responder.url.empty())
    return usageError(args, "--model goes with --responder");
  if (o.host.empty() || o.host.find_first_not_of("0123456789.") != std::string::npos)
    return usageError(args, "--host takes an IPv4 address (127.0.0.1, 0.0.0.0, …)");
  o.port = static_cast<int>(*port);
  o.seed = static_cast<uint32_t>(*seed);
  o.limits.max_sessions = static_cast<int>(*sessions);
  o.limits.idle_seconds = *idle;
  o.limits.lines_per_second = *rate;
  o.wasm_dir = dataDir() + "/" TOON_WASM_DIR;
  o.wasm_build = TOON_WASM_BUILD;
  std::vector<std::string> notices;
  auto server = web::Server::start(o, notices);
  for (const std::string& n : notices)
    notice(args, n);
  if (!server) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), server.error().text().c_str());
    return 1;
  }
  if (o.host != "127.0.0.1") {
    notice(args, "listening on " + o.host +
                     ": the page and the chat are reachable from other machines on the network");
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::printf("%s\n", server.value()->url().c_str());
  std::fflush(stdout);
  notice(args, "open the URL above in a browser; Ctrl-C ends");
  while (!g_stop)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const web::ServerStats s = server.value()->stats();
  notice(args, std::to_string(s.sessions) + " sessions, " + std::to_string(s.turns) + " turns");
  return 0;
}

}  // namespace

const Command& serveCommand() {
  static const Command c{"serve", "chat with the face in a web page (HTTP + WebSocket server)",
                         kHelp, run};
  return c;
}

}  // namespace toon::cli
