// A Responder that asks a language model: an OpenAI-compatible chat-completions endpoint (a local
// llama.cpp server, for one), streamed so the face can start speaking at the first sentence, with
// a mood tag asked for, and the AIML bot answering whenever the endpoint cannot.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "toon/base/result.h"
#include "toon/dialog/responder.h"

namespace toon::dialog {

struct LlmOptions {
  // http://host[:port][/path] (https:// too: Debian's cpp-httplib is built with OpenSSL), as
  // OpenAI clients take it: no path or "/": POST to /v1/chat/completions; a base whose last
  // segment is a version or "openai" (…/v1, …/api/v1, …/v1beta/openai) gets /chat/completions;
  // any other path (…/v1/chat/completions, a server's own) is used as it is.
  std::string url;
  // Sent as "Authorization: Bearer KEY"; empty: TOONFACE_API_KEY, else OPENAI_API_KEY, from the
  // environment when the responder is made; none: no Authorization header. Never in a notice.
  std::string api_key;
  std::string model = "toonface";    // the request's "model" (llama.cpp ignores it)
  std::string system_prompt;         // empty: one that asks for [mood:…] and short spoken replies
  int connect_timeout_ms = 3000;     // to connect
  int read_timeout_ms = 20000;       // the longest wait for the next bytes (a CPU model's first)
  int reply_timeout_ms = 60000;      // the whole reply; past it, what has come is said
  int retry_after_ms = 30000;        // after a failure the AIML bot answers this long, then retry
  size_t reply_bytes = 4000;         // reply text kept; the rest is not read
  size_t response_bytes = 1u << 20;  // bytes read from the server for one reply, events and all
  size_t history_turns = 8;          // earlier exchanges sent along (user + assistant each)
  int max_tokens = 300;              // asked of the model
};

// Where a chat-completions endpoint is.
struct Endpoint {
  std::string scheme;  // "http" or "https"
  std::string host;    // name, IPv4, or IPv6 without brackets
  int port = 0;
  std::string path;  // "/v1/chat/completions" or the URL's own
};

// Reads a responder URL: http(s)://host[:port][/path], no user, query or fragment. The error
// names the URL and what is wrong with it.
base::Result<Endpoint> parseEndpoint(std::string_view url);

class LlmResponder final : public Responder {
 public:
  // Fails on a URL it cannot use; the endpoint is not contacted until the first reply.
  // `fallback` answers when the endpoint is unreachable, times out or errs (one notice each time
  // it takes over), and gives the name.
  static base::Result<std::unique_ptr<LlmResponder>> create(LlmOptions options,
                                                            std::unique_ptr<Responder> fallback);
  ~LlmResponder() override;
  std::string name() const override;

 protected:
  Reply answer(std::string_view line, const SentenceSink& on_sentence) override;

 private:
  struct Impl;
  explicit LlmResponder(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace toon::dialog
