// toon::web::Server: `toonface serve` — an HTTP + WebSocket server (its own transport,
// src/transport.h) that serves the chat page, the face and the WebAssembly module, and gives every
// WebSocket connection its own conversation with the bot, streamed as reply text, audio chunks
// and FAP frames (protocol.h, docs/web.md).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "toon/base/result.h"
#include "toon/speech/synthesizer.h"
#include "toon/talk/limits.h"
#include "toon/talk/responders.h"

namespace toon::web {

// Bounds on what users can make the server do; each is listed in docs/formats.md.
struct Limits {
  int max_sessions = 32;          // WebSocket connections at once; more are told so and closed
  size_t line_bytes = 500;        // a line longer than this is refused (not cut)
  double lines_per_second = 2.0;  // a session's sustained rate; a burst of `burst` is allowed
  int burst = 4;
  int strikes = 10;                              // refused messages before the session is closed
  size_t reply_bytes = talk::kReplyBytes;        // a longer reply is cut at a character boundary
  double speech_seconds = talk::kSpeechSeconds;  // a reply's speech stops here
  double idle_seconds = 300.0;    // a session with no message for this long is closed
  size_t message_bytes = 4096;    // a WebSocket message (or HTTP request) larger closes it
  double request_seconds = 10.0;  // an HTTP request not complete in this time is dropped
};

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;   // 0: any free port
  std::string face;  // .glb served as the face and deformed for the FAP frames' rig
  std::string sets;  // viseme and emotion sets
  std::string bot;   // AIML bot folder, loaded once; each session has its own predicates
  talk::ResponderOptions responder;  // a chat-completions endpoint before the bot, or none
  speech::VoiceOptions voice;
  std::string wasm_dir;    // the wasm build's output: toonface_face.js and toonface_face.wasm
  std::string wasm_build;  // the command that builds them, for the error when they are missing
  double fps = 25.0;
  float intensity = talk::kDefaultMoodIntensity;  // × the bot's moods
  float articulation = 1.0f;                      // × the viseme sets
  uint32_t seed = 0;                              // the bot's <random> choices; 0: from the system
  Limits limits;
  bool page = true;  // serve the page and the wasm module (the load test only talks)
};

// Counters since the server started, for the load test and the tests.
struct ServerStats {
  int sessions_now = 0;
  int64_t sessions = 0;   // opened in all
  int64_t refused = 0;    // connections turned away (full)
  int64_t turns = 0;      // replies made
  int64_t errors = 0;     // messages refused with an error
  int64_t http = 0;       // HTTP requests answered
  int64_t fap_bytes = 0;  // FAP messages' payload bytes sent
  int64_t audio_bytes = 0;
};

class Server {
 public:
  // Loads the face, its sets and the bot, checks the page and wasm files are there, and starts
  // listening. Fails with one line: a missing face or bot, the wasm output missing (naming the
  // command that builds it), the page not bundled, a port in use.
  static base::Result<std::unique_ptr<Server>> start(const ServeOptions& options,
                                                     std::vector<std::string>& notices);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // The URL to open: http://HOST:PORT/ with the port it listens on.
  std::string url() const;
  int port() const;
  ServerStats stats() const;

  struct Impl;

 private:
  explicit Server(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The page's script bundle was made at build time (esbuild found in engine/web/page/node_modules).
bool pageBuilt();

}  // namespace toon::web
