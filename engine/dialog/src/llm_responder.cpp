// SPDX-License-Identifier: GPL-3.0-or-later
// The only code in toonface that includes cpp-httplib (a client here; the tests run its server).
#include "toon/dialog/llm_responder.h"

#include <httplib.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>

#include "toon/dialog/chat_stream.h"

namespace toon::dialog {
namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kMaxUrl = 2048;
constexpr size_t kErrorBody = 4096;  // bytes of an error answer kept, to quote its message

std::string jsonString(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// What went wrong, in words, for the notice.
std::string said(httplib::Error e) {
  switch (e) {
    case httplib::Error::Connection:
      return "cannot be reached";
    case httplib::Error::ConnectionTimeout:
      return "did not take the connection in time";
    case httplib::Error::Read:
      return "stopped sending (read timeout or connection closed)";
    case httplib::Error::Write:
      return "did not take the request";
    case httplib::Error::SSLConnection:
      return "refused the TLS connection";
    case httplib::Error::SSLLoadingCerts:
      return "needs certificates that cannot be loaded";
    case httplib::Error::SSLServerVerification:
      return "has a certificate that does not verify";
    default:
      return "failed (" + httplib::to_string(e) + ")";
  }
}

// Whether a URL path's last segment is what OpenAI clients take as a base: v1, v2beta, openai.
bool baseLike(std::string_view segment) {
  if (segment == "openai") return true;
  if (segment.size() < 2 || segment[0] != 'v' || segment[1] < '0' || segment[1] > '9') return false;
  size_t i = 1;
  while (i < segment.size() && segment[i] >= '0' && segment[i] <= '9')
    ++i;
  const std::string_view rest = segment.substr(i);
  return rest.empty() || rest == "beta" || rest == "alpha";
}

void setTimeout(int ms, const std::function<void(time_t, time_t)>& set) {
  set(ms / 1000, static_cast<time_t>(ms % 1000) * 1000);
}

}  // namespace

base::Result<Endpoint> parseEndpoint(std::string_view url) {
  const auto bad = [&](const std::string& why) {
    return base::plainError("--responder " + std::string(url.substr(0, 200)) + ": " + why);
  };
  if (url.size() > kMaxUrl) return bad("longer than 2048 bytes");
  Endpoint e;
  std::string lower;
  for (const char c : url.substr(0, 8))
    lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  std::string_view rest;
  if (lower.compare(0, 7, "http://") == 0) {
    e.scheme = "http";
    e.port = 80;
    rest = url.substr(7);
  } else if (lower.compare(0, 8, "https://") == 0) {
    e.scheme = "https";
    e.port = 443;
    rest = url.substr(8);
  } else {
    return bad("must start with http:// or https:// (e.g. http://127.0.0.1:8080)");
  }
  for (const char c : rest) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u >= 0x7f) return bad("holds a space or a character that is not ASCII");
    if (c == '@') return bad("a user name or password in the URL is not supported");
    if (c == '?' || c == '#') return bad("a query or fragment is not supported");
  }
  const size_t slash = rest.find('/');
  std::string_view authority = rest.substr(0, slash);
  const std::string_view path = slash == std::string_view::npos ? "" : rest.substr(slash);
  std::string_view port;
  if (!authority.empty() && authority.front() == '[') {
    const size_t close = authority.find(']');
    if (close == std::string_view::npos) return bad("an IPv6 address needs its ']'");
    e.host = std::string(authority.substr(1, close - 1));
    for (const char c : e.host)
      if (!(std::isxdigit(static_cast<unsigned char>(c)) || c == ':' || c == '.'))
        return bad("not an IPv6 address between [ and ]");
    authority.remove_prefix(close + 1);
    if (!authority.empty() && authority.front() != ':') return bad("junk after the IPv6 address");
    if (!authority.empty()) port = authority.substr(1);
  } else {
    const size_t colon = authority.find(':');
    e.host = std::string(authority.substr(0, colon));
    if (colon != std::string_view::npos) port = authority.substr(colon + 1);
    for (const char c : e.host)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-'))
        return bad("the host name holds '" + std::string(1, c) + "'");
  }
  if (e.host.empty()) return bad("names no host");
  if (e.host.size() > 253) return bad("the host name is longer than 253 bytes");
  if (!port.empty() || authority.find(':') != std::string_view::npos) {
    if (port.empty() || port.size() > 5) return bad("the port must be a number 1 to 65535");
    int p = 0;
    for (const char c : port) {
      if (c < '0' || c > '9') return bad("the port must be a number 1 to 65535");
      p = p * 10 + (c - '0');
    }
    if (p < 1 || p > 65535) return bad("the port must be a number 1 to 65535");
    e.port = p;
  }
  // As OpenAI clients take it: a base URL (…/v1) gets /chat/completions, the full path is kept.
  std::string p(path);
  while (!p.empty() && p.back() == '/')
    p.pop_back();
  constexpr std::string_view kCompletions = "/chat/completions";
  if (p.empty()) {
    e.path = "/v1/chat/completions";
  } else if (baseLike(std::string_view(p).substr(p.rfind('/') + 1))) {
    e.path = p + std::string(kCompletions);  // …/v1, …/openai/v1, …/v1beta/openai
  } else {
    e.path = p;  // …/chat/completions, or a server's own path
  }
  return e;
}

struct LlmResponder::Impl {
  LlmOptions options;
  Endpoint endpoint;
  std::unique_ptr<Responder> fallback;
  std::deque<std::pair<std::string, std::string>> history;  // (user, assistant), oldest first
  Clock::time_point down_until{};
  bool failing = false;  // the last try failed: its notice was given

  std::string systemPrompt() const {
    if (!options.system_prompt.empty()) return options.system_prompt;
    return "You are " + fallback->name() +
           ", a friendly talking cartoon face in toonface. Your words are spoken aloud with "
           "lip-sync, so answer in one to three short sentences of plain text: no lists, no "
           "markdown, no emoji. Begin every reply with a mood tag for the face, exactly one of "
           "[mood:joy] [mood:sadness] [mood:anger] [mood:fear] [mood:disgust] [mood:surprise] "
           "[mood:neutral], the one that matches your reply.";
  }

  std::string body(std::string_view line) const {
    std::string b =
        "{\"model\":" + jsonString(options.model) +
        ",\"stream\":true,\"max_tokens\":" + std::to_string(options.max_tokens) +
        ",\"messages\":[{\"role\":\"system\",\"content\":" + jsonString(systemPrompt()) + "}";
    for (const auto& [user, assistant] : history) {
      b += ",{\"role\":\"user\",\"content\":" + jsonString(user) + "}";
      b += ",{\"role\":\"assistant\",\"content\":" + jsonString(assistant) + "}";
    }
    b += ",{\"role\":\"user\",\"content\":" + jsonString(line) + "}]}";
    return b;
  }

  // One request. Fills `reply` (and hands on its sentences); returns what went wrong, or "".
  std::string ask(std::string_view line, const SentenceSink& on_sentence, Reply& reply) {
    const std::string host =
        endpoint.host.find(':') != std::string::npos ? "[" + endpoint.host + "]" : endpoint.host;
    httplib::Client client(endpoint.scheme + "://" + host + ":" + std::to_string(endpoint.port));
    setTimeout(options.connect_timeout_ms,
               [&](time_t s, time_t us) { client.set_connection_timeout(s, us); });
    setTimeout(options.read_timeout_ms,
               [&](time_t s, time_t us) { client.set_read_timeout(s, us); });
    setTimeout(options.read_timeout_ms,
               [&](time_t s, time_t us) { client.set_write_timeout(s, us); });
    client.set_keep_alive(false);
    client.set_follow_location(false);

    ReplyAssembler assembler(options.reply_bytes, on_sentence);
    SseLines sse;
    const Clock::time_point start = Clock::now();
    int status = 0;
    bool streamed = true;  // text/event-stream, else one JSON answer
    bool done = false, cut = false, timed_out = false;
    std::string problem, raw;
    size_t received = 0;

    httplib::Request req;
    req.method = "POST";
    req.path = endpoint.path;
    req.headers = {{"Accept", "text/event-stream"}, {"Content-Type", "application/json"}};
    if (!options.api_key.empty()) req.headers.emplace("Authorization", "Bearer " + options.api_key);
    req.body = body(line);
    req.response_handler = [&](const httplib::Response& r) {
      status = r.status;
      streamed = r.get_header_value("Content-Type").find("text/event-stream") != std::string::npos;
      return true;
    };
    const auto on_event = [&](std::string_view data) {
      if (data == "[DONE]") {
        done = true;
        return false;
      }
      auto delta = chatDelta(data);
      if (!delta) {
        problem = "sent an event that is not JSON (column " + std::to_string(delta.error().column) +
                  ": " + delta.error().message + ")";
        return false;
      }
      if (!delta.value().error.empty()) {
        problem = "reported an error: " + delta.value().error.substr(0, 200);
        return false;
      }
      if (!assembler.add(delta.value().text)) {
        cut = true;
        return false;
      }
      return true;
    };
    req.content_receiver = [&](const char* data, size_t n, uint64_t, uint64_t) {
      received += n;
      if (std::chrono::duration<double, std::milli>(Clock::now() - start).count() >
          options.reply_timeout_ms) {
        timed_out = true;
        return false;
      }
      if (status != 200) {
        raw.append(data, std::min(n, kErrorBody - std::min(kErrorBody, raw.size())));
        return raw.size() < kErrorBody;
      }
      if (received > options.response_bytes) {
        cut = true;
        return false;
      }
      if (!streamed) {
        raw.append(data, n);
        return true;
      }
      if (!sse.feed(std::string_view(data, n), on_event)) {
        if (!done && !cut && problem.empty()) problem = "sent a line over 64 KiB";
        return false;
      }
      return true;
    };
    httplib::Response res;
    httplib::Error error = httplib::Error::Success;
    const bool sent = client.send(req, res, error);
    const bool ours = done || cut || timed_out || !problem.empty();  // we stopped reading
    if (!sent && !ours && error != httplib::Error::Success && !assembler.text().empty()) {
      // Sentences were handed on already (spoken, shown): the turn ends with them and one
      // notice, never with the AIML reply after them. A sentence left unfinished is not said.
      reply.text = assembler.text();
      reply.mood = assembler.mood();
      reply.notices.push_back("the language model " + said(error) +
                              " in the middle of its reply; what it had said is kept");
      return "";
    }
    if (status != 0 && status != 200) {
      std::string message;
      if (auto d = chatDelta(raw); d && !d.value().error.empty()) message = d.value().error;
      return "answered HTTP " + std::to_string(status) +
             (message.empty() ? "" : ": " + message.substr(0, 200));
    }
    if (!sent && !ours && error != httplib::Error::Success) return said(error);
    if (!problem.empty() && assembler.text().empty()) return problem;
    if (!streamed && status == 200) {
      auto d = chatDelta(raw);
      if (!d) return "sent an answer that is not JSON";
      if (!d.value().error.empty()) return "reported an error: " + d.value().error.substr(0, 200);
      assembler.add(d.value().text);
    }
    assembler.finish();
    if (assembler.text().empty()) {
      return timed_out ? "sent nothing in " + std::to_string(options.reply_timeout_ms) + " ms"
                       : "sent an empty reply";
    }
    reply.text = assembler.text();
    reply.mood = assembler.mood();
    if (cut || assembler.cut()) {
      reply.notices.push_back("the language model's reply was cut at " +
                              std::to_string(options.reply_bytes) + " bytes");
    }
    if (timed_out) {
      reply.notices.push_back("the language model took over " +
                              std::to_string(options.reply_timeout_ms) +
                              " ms; what it had said is kept");
    }
    if (!problem.empty()) reply.notices.push_back("the language model " + problem);
    return "";
  }
};

LlmResponder::LlmResponder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LlmResponder::~LlmResponder() = default;

base::Result<std::unique_ptr<LlmResponder>> LlmResponder::create(
    LlmOptions options, std::unique_ptr<Responder> fallback) {
  auto endpoint = parseEndpoint(options.url);
  if (!endpoint) return endpoint.error();
  auto impl = std::make_unique<Impl>();
  impl->options = std::move(options);
  if (impl->options.api_key.empty()) {
    for (const char* name : {"TOONFACE_API_KEY", "OPENAI_API_KEY"}) {
      const char* key = std::getenv(name);
      if (key != nullptr && *key != '\0') {
        impl->options.api_key = key;
        break;
      }
    }
  }
  for (const char c : impl->options.api_key) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      return base::plainError(
          "the API key (TOONFACE_API_KEY or OPENAI_API_KEY) holds a control "
          "character");
  }
  impl->endpoint = std::move(endpoint.value());
  impl->fallback = std::move(fallback);
  return std::unique_ptr<LlmResponder>(new LlmResponder(std::move(impl)));
}

std::string LlmResponder::name() const {
  return impl_->fallback->name();
}

Reply LlmResponder::answer(std::string_view line, const SentenceSink& on_sentence) {
  Impl& m = *impl_;
  if (Clock::now() >= m.down_until) {
    Reply reply;
    const std::string why = m.ask(line, on_sentence, reply);
    if (why.empty()) {
      m.failing = false;
      m.history.emplace_back(
          std::string(line),
          "[mood:" + reply.mood.value_or(Mood{"neutral", 0}).emotion + "] " + reply.text);
      while (m.history.size() > m.options.history_turns)
        m.history.pop_front();
      return reply;
    }
    m.down_until = Clock::now() + std::chrono::milliseconds(m.options.retry_after_ms);
    Reply r = m.fallback->reply(line, on_sentence);
    if (!m.failing) {
      r.notices.insert(r.notices.begin(), "the chat endpoint " + m.options.url + " " + why + "; " +
                                              m.fallback->name() +
                                              "'s AIML answers instead (the endpoint is tried "
                                              "again in " +
                                              std::to_string(m.options.retry_after_ms / 1000) +
                                              " s)");
    }
    m.failing = true;
    return r;
  }
  return m.fallback->reply(line, on_sentence);
}

}  // namespace toon::dialog
