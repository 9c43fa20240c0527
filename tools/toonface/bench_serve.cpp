// toonface bench serve: the load test of toonface serve on loopback — many clients at once, each
// its own conversation, every reply checked whole (text, audio, FAP frames, end), the latency from
// a line sent to its first FAP frame beside one client alone (the baseline, in the same run), the
// FAP stream's bitrate and the process's memory.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <thread>

#include "bench.h"
#include "data_dir.h"
#include "toon/speech/synthesizer.h"
#include "toon/web/client.h"
#include "toon/web/protocol.h"
#include "toon/web/server.h"

namespace toon::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kLines[] = {"hello",
                                  "what is your name?",
                                  "my name is Ada",
                                  "how are you?",
                                  "tell me a joke",
                                  "what can you do?",
                                  "what is a viseme?",
                                  "do you like music?",
                                  "what is my name?",
                                  "are you a robot?",
                                  "why?",
                                  "thank you"};
constexpr size_t kLineCount = sizeof kLines / sizeof kLines[0];

double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// The process's resident memory (VmRSS) in MB.
double rssMb() {
  std::ifstream in("/proc/self/status");
  std::string word;
  while (in >> word) {
    if (word == "VmRSS:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
  }
  return 0;
}

struct TurnResult {
  double reply_ms = 0, audio_ms = 0, fap_ms = 0, end_ms = 0;
  double seconds = 0;  // the speech
  int64_t frames = 0, fap_wire_bytes = 0;
  bool whole = false;  // text, audio, frames numbered without a gap, and the end agree
  std::string problem;
};

// The number after "key": in a JSON object the server wrote.
double field(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\":");
  return at == std::string::npos ? -1 : std::atof(json.c_str() + at + key.size() + 3);
}

// One line sent and its reply taken whole.
TurnResult oneTurn(web::Client& c, const std::string& line, int expected_turn) {
  TurnResult r;
  const Clock::time_point sent = Clock::now();
  if (!c.send(line)) {
    r.problem = "the connection closed";
    return r;
  }
  std::array<int32_t, fap::kFapCount> previous{};
  int64_t samples = 0, next_frame = 0;
  bool replied = false;
  while (true) {
    std::optional<web::Client::Message> m = c.next(30.0);
    if (!m) {
      r.problem = "no message for 30 s";
      return r;
    }
    if (m->opcode == 1) {
      const std::string& j = m->bytes;
      if (j.find("\"type\":\"reply\"") != std::string::npos) {
        replied = static_cast<int>(field(j, "turn")) == expected_turn;
        r.reply_ms = msBetween(sent, m->at);
      } else if (j.find("\"type\":\"end\"") != std::string::npos) {
        r.end_ms = msBetween(sent, m->at);
        r.seconds = field(j, "seconds");
        r.whole = replied && field(j, "frames") == static_cast<double>(next_frame) &&
                  field(j, "samples") == static_cast<double>(samples) && samples > 0 &&
                  next_frame > 0;
        if (!r.whole) r.problem = "the end does not match what arrived: " + j;
        return r;
      } else if (j.find("\"type\":\"error\"") != std::string::npos) {
        r.problem = j;
        return r;
      }
      continue;
    }
    std::string error;
    const auto bytes =
        std::span(reinterpret_cast<const uint8_t*>(m->bytes.data()), m->bytes.size());
    const std::optional<web::Decoded> d = web::decode(bytes, previous, error);
    if (!d) {
      r.problem = error;
      return r;
    }
    if (d->kind == web::Kind::audio) {
      if (samples == 0) r.audio_ms = msBetween(sent, m->at);
      if (d->first != samples) r.problem = "an audio chunk out of place";
      samples += static_cast<int64_t>(d->pcm.size());
    } else {
      if (next_frame == 0) r.fap_ms = msBetween(sent, m->at);
      if (d->first != next_frame) r.problem = "FAP frames out of place";
      next_frame += static_cast<int64_t>(d->frames.size());
      // what the wire carries: the message and its WebSocket header (2 or 4 bytes from a server)
      r.fap_wire_bytes += static_cast<int64_t>(m->bytes.size() + (m->bytes.size() < 126 ? 2 : 4));
    }
    r.frames = next_frame;
  }
}

struct Run {
  std::vector<TurnResult> turns;
  int failures = 0;
  std::string first_problem;
  double seconds = 0;
};

// `clients` conversations at once, `turns` lines each; with `listen`, each client says its first
// line at a moment of the first second (people do not press Enter together) and waits for each
// reply's speech to play out before its next line (as a person listens); without, they all start
// together and send each line as soon as the last reply ended (the worst case).
Run load(int port, int clients, int turns, bool listen) {
  Run run;
  std::mutex mutex;
  std::vector<std::thread> threads;
  const Clock::time_point start = Clock::now();
  for (int i = 0; i < clients; ++i) {
    threads.emplace_back([&, i] {
      std::vector<TurnResult> mine;
      std::string problem;
      auto c = web::Client::connect("127.0.0.1", port);
      if (!c) {
        problem = c.error().text();
      } else if (auto hello = c.value()->next(10.0); !hello || hello->opcode != 1) {
        problem = "no hello";
      } else {
        if (listen) {
          std::mt19937 random(static_cast<uint32_t>(i) + 1);
          std::this_thread::sleep_for(std::chrono::milliseconds(random() % 1000));
        }
        for (int t = 0; t < turns; ++t) {
          TurnResult r = oneTurn(
              *c.value(), kLines[(static_cast<size_t>(i) + static_cast<size_t>(t)) % kLineCount],
              t + 1);
          if (!r.problem.empty() && problem.empty()) problem = r.problem;
          const double listen_ms = listen ? r.seconds * 1000.0 - (r.end_ms - r.audio_ms) : 0;
          mine.push_back(std::move(r));
          if (!problem.empty()) break;
          if (listen_ms > 0)
            std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(listen_ms));
        }
      }
      const std::lock_guard<std::mutex> lock(mutex);
      for (TurnResult& r : mine)
        run.turns.push_back(std::move(r));
      if (!problem.empty()) {
        ++run.failures;
        if (run.first_problem.empty()) run.first_problem = problem;
      }
    });
  }
  for (std::thread& t : threads)
    t.join();
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

}  // namespace

int benchServe(Args& args) {
  const std::optional<int64_t> clients_opt = args.integer("--clients", 1, 200, 20);
  const std::optional<int64_t> turns_opt = args.integer("--turns", 1, 1000, 10);
  if (!args.finish()) return 2;
  const int clients = static_cast<int>(*clients_opt), turns = static_cast<int>(*turns_opt);
  web::ServeOptions o;
  o.port = 0;
  o.face = bundledFacePaths().front();
  o.sets = bundledSetsPath(o.face);
  o.bot = bundledBotPath();
  o.seed = 1;
  o.page = false;
  o.limits.max_sessions = clients + 2;
  o.limits.lines_per_second = 100;  // the clients pace themselves
  o.limits.burst = 100;
  std::vector<std::string> notices;
  const double rss_before = rssMb();
  auto server = web::Server::start(o, notices);
  if (!server) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), server.error().text().c_str());
    return 1;
  }
  const int port = server.value()->port();
  // The peak memory while the clients run, read every 50 ms.
  std::atomic<bool> done{false};
  std::atomic<double> rss_peak{rssMb()};
  std::thread watch([&] {
    while (!done) {
      rss_peak = std::max(rss_peak.load(), rssMb());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  (void)load(port, 1, 1, false);  // espeak-ng loads its voice once
  const double rss_ready = rssMb();
  const Run alone = load(port, 1, turns, true);
  const Run paced = load(port, clients, turns, true);
  const double rss_after_paced = rssMb();
  const Run burst = load(port, clients, turns, false);
  done = true;
  watch.join();
  const double rss_after = rssMb();

  BenchReport report("serve");
  report.line(
      "bench serve: on loopback, %d clients at once × %d turns each (the bundled bot, pip)\n",
      clients, turns);
  report.line("  %-52s %8s %8s %8s\n", "ms from the line sent", "p50", "p95", "max");
  const auto rows = [&](const char* name, const Run& r) {
    std::vector<double> reply, audio, faps;
    for (const TurnResult& t : r.turns) {
      reply.push_back(t.reply_ms);
      audio.push_back(t.audio_ms);
      faps.push_back(t.fap_ms);
    }
    const auto row = [&](const std::string& what, const std::vector<double>& v) {
      report.figure(figureKey(std::string(name) + " " + what + " p50 ms"), percentile(v, 0.5));
      report.figure(figureKey(std::string(name) + " " + what + " p95 ms"), percentile(v, 0.95));
      report.line("  %-52s %8.2f %8.2f %8.2f\n", (std::string(name) + ": " + what).c_str(),
                  percentile(v, 0.5), percentile(v, 0.95), percentile(v, 1.0));
    };
    row("reply text", reply);
    row("first audio", audio);
    row("first FAP frame", faps);
    int whole = 0;
    for (const TurnResult& t : r.turns)
      whole += t.whole ? 1 : 0;
    report.line("  %-52s %d of %d whole, %d clients failed, %.1f s%s%s\n",
                (std::string(name) + ": replies").c_str(), whole,
                r.turns.empty() ? 0 : static_cast<int>(r.turns.size()), r.failures, r.seconds,
                r.first_problem.empty() ? "" : "; first problem: ", r.first_problem.c_str());
    report.figure(figureKey(std::string(name) + " replies whole"), whole);
    report.figure(figureKey(std::string(name) + " client failures"), r.failures);
    return percentile(faps, 0.95);
  };
  const double base = rows("1 client alone (baseline)", alone);
  const double p95 = rows((std::to_string(clients) + " clients, listening").c_str(), paced);
  const double p95_burst = rows((std::to_string(clients) + " clients, no pause").c_str(), burst);
  report.line(
      "  p95 first FAP frame, %d listening clients / 1 alone: %.2fx (target: p95 < 100 ms)\n",
      clients, base > 0 ? p95 / base : 0.0);
  report.line("  p95 first FAP frame, %d clients with no pause / 1 alone: %.2fx\n", clients,
              base > 0 ? p95_burst / base : 0.0);
  report.figure("listening_p95_first_fap_ratio", base > 0 ? p95 / base : 0.0);
  // The FAP stream's bitrate over all turns: its bytes on the wire per second of the frames' time.
  int64_t bytes = 0, frames = 0;
  for (const Run* r : {&alone, &paced, &burst})
    for (const TurnResult& t : r->turns) {
      bytes += t.fap_wire_bytes;
      frames += t.frames;
    }
  const double kbps = frames > 0 ? bytes * 8.0 / (static_cast<double>(frames) / o.fps) / 1000.0 : 0;
  report.line(
      "  FAP stream: %.2f kbit/s at %.0f fps (%.1f bytes a frame, WebSocket headers in);"
      " the PCM beside it: %.1f kbit/s\n",
      kbps, o.fps, frames > 0 ? static_cast<double>(bytes) / frames : 0.0,
      speech::kSampleRate * 16 / 1000.0);
  report.figure("fap_kbit_per_s", kbps);
  report.line(
      "  memory (VmRSS, server and clients in one process): %.1f MB at start, %.1f ready, "
      "%.1f after the listening run, %.1f after all; peak %.1f MB\n",
      rss_before, rss_ready, rss_after_paced, rss_after, rss_peak.load());
  report.figure("rss_peak_mb", rss_peak.load());
  report.figure("rss_after_mb", rss_after);
  const web::ServerStats s = server.value()->stats();
  report.line("  server: %lld sessions, %lld turns, %lld refused messages; %d sessions open now\n",
              static_cast<long long>(s.sessions), static_cast<long long>(s.turns),
              static_cast<long long>(s.errors), s.sessions_now);
  return alone.failures + paced.failures + burst.failures == 0 ? 0 : 1;
}

}  // namespace toon::cli
