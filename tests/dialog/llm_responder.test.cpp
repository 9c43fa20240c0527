// The chat-completions responder against a real HTTP server on loopback (cpp-httplib's, in this
// process): a reply streamed in pieces and spoken sentence by sentence, a server that hangs, one
// that answers 500, one that gives no mood tag, none at all; and the stream's pieces alone.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>
#include <httplib.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <thread>

#include "toon/dialog/chat_stream.h"
#include "toon/dialog/llm_responder.h"

using namespace toon;
using namespace toon::dialog;

namespace {

// A server on 127.0.0.1 and a free port, running on its own thread until destroyed.
struct LoopbackServer {
  httplib::Server server;
  std::thread thread;
  int port = 0;

  LoopbackServer() = default;
  void start() {
    port = server.bind_to_any_port("127.0.0.1");
    REQUIRE(port > 0);
    thread = std::thread([this] { server.listen_after_bind(); });
    // stop() before the thread listens would do nothing and leave it accepting for ever.
    for (int i = 0; i < 10000 && !server.is_running(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    REQUIRE(server.is_running());
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port); }
  ~LoopbackServer() {
    server.stop();
    if (thread.joinable()) thread.join();
  }
};

// A gate one side waits at (with a limit) until the other opens it.
struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  bool open = false;
  void release() {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      open = true;
    }
    cv.notify_all();
  }
  bool wait(std::chrono::milliseconds limit) {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, limit, [this] { return open; });
  }
};

std::unique_ptr<Responder> aimlFallback() {
  Bot bot;
  const LoadReport r = bot.loadText(
      "<aiml><category><pattern>*</pattern><template>The AIML bot answers.<oob><emotion "
      "intensity=\"0.4\">surprise</emotion></oob></template></category></aiml>",
      "fallback.aiml");
  REQUIRE(r.problems.empty());
  return std::make_unique<AimlResponder>(std::move(bot));
}

std::unique_ptr<LlmResponder> responderFor(const std::string& url, int read_timeout_ms = 5000) {
  LlmOptions o;
  o.url = url;
  o.read_timeout_ms = read_timeout_ms;
  o.connect_timeout_ms = 2000;
  auto r = LlmResponder::create(std::move(o), aimlFallback());
  REQUIRE(r.ok());
  return std::move(r.value());
}

std::string event(const std::string& content) {
  return "data: {\"choices\":[{\"index\":0,\"delta\":{\"content\":\"" + content + "\"}}]}\n\n";
}

}  // namespace

TEST_CASE("llm responder: a streamed reply is handed on sentence by sentence before it ends") {
  LoopbackServer s;
  Gate first_sentence_seen;
  bool released_by_client = false;
  std::string first_body, second_body;
  int requests = 0;
  s.server.Post("/v1/chat/completions", [&](const httplib::Request& req, httplib::Response& res) {
    (++requests == 1 ? first_body : second_body) = req.body;
    res.set_chunked_content_provider("text/event-stream", [&](size_t, httplib::DataSink& sink) {
      const std::string a =
          "data: {\"choices\":[{\"delta\":{\"role\":\"assistant\"}}]}\n\n" + event("[mo");
      const std::string b = event("od:joy] Hello there! I am");
      sink.write(a.data(), a.size());
      sink.write(b.data(), b.size());
      // The rest only once the client has said the first sentence (or 5 s have gone).
      released_by_client = first_sentence_seen.wait(std::chrono::milliseconds(5000));
      const std::string c = event(" streaming \\u00e9t\\u00e9. Bye") + ": a comment\n\n";
      const std::string d = "data: [DONE]\n\n";
      sink.write(c.data(), c.size());
      sink.write(d.data(), d.size());
      sink.done();
      return true;
    });
  });
  s.start();
  auto responder = responderFor(s.url());
  CHECK(responder->name() == "bot");  // the fallback's
  std::vector<std::string> said;
  std::vector<std::string> moods;
  const Reply r =
      responder->reply("hi there", [&](std::string_view sentence, const std::optional<Mood>& mood) {
        said.emplace_back(sentence);
        moods.push_back(mood ? mood->emotion : "none");
        if (said.size() == 1) first_sentence_seen.release();
      });
  CHECK(released_by_client);  // the first sentence came while the server still held the rest
  CHECK(r.text == "Hello there! I am streaming \xC3\xA9t\xC3\xA9. Bye");
  REQUIRE(r.mood.has_value());
  CHECK(r.mood->emotion == "joy");
  CHECK(r.notices.empty());
  CHECK(said ==
        std::vector<std::string>{"Hello there!", "I am streaming \xC3\xA9t\xC3\xA9.", "Bye"});
  CHECK(moods == std::vector<std::string>{"joy", "joy", "joy"});
  // What was asked: streamed, a system prompt asking for the mood tag, the line.
  CHECK(first_body.find("\"stream\":true") != std::string::npos);
  CHECK(first_body.find("[mood:joy]") != std::string::npos);
  CHECK(first_body.find("{\"role\":\"user\",\"content\":\"hi there\"}") != std::string::npos);
  // The next request carries the exchange before it, the mood tag kept on the reply.
  responder->reply("and again");
  CHECK(second_body.find("{\"role\":\"assistant\",\"content\":\"[mood:joy] Hello there! I am "
                         "streaming \xC3\xA9t\xC3\xA9. Bye\"}") != std::string::npos);
}

TEST_CASE("llm responder: a reply without a mood tag is neutral, and a whole JSON answer is read") {
  LoopbackServer s;
  s.server.Post("/v1/chat/completions", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(event("Just text.") + event(" No tag here.") + "data: [DONE]\n\n",
                    "text/event-stream");
  });
  s.server.Post("/whole", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(
        "{\"choices\":[{\"message\":{\"role\":\"assistant\",\"content\":\"[mood: sad 0.4] Oh "
        "dear.\"}}]}",
        "application/json");
  });
  s.start();
  auto plain = responderFor(s.url());
  const Reply r = plain->reply("hello");
  CHECK(r.text == "Just text. No tag here.");
  REQUIRE(r.mood.has_value());
  CHECK(r.mood->emotion == "neutral");
  CHECK(r.notices.empty());
  auto whole = responderFor(s.url() + "/whole");
  const Reply w = whole->reply("hello");
  CHECK(w.text == "Oh dear.");
  REQUIRE(w.mood.has_value());
  CHECK(w.mood->emotion == "sadness");
  CHECK(w.mood->intensity == doctest::Approx(0.4f));
}

TEST_CASE("llm responder: a server that hangs times out and the AIML bot answers, one notice") {
  LoopbackServer s;
  Gate release;
  s.server.Post("/v1/chat/completions", [&](const httplib::Request&, httplib::Response& res) {
    release.wait(std::chrono::milliseconds(10000));
    res.set_content(event("too late"), "text/event-stream");
  });
  s.start();
  auto responder = responderFor(s.url(), 300);
  const Reply r = responder->reply("hello?");
  release.release();
  CHECK(r.text == "The AIML bot answers.");
  REQUIRE(r.mood.has_value());
  CHECK(r.mood->emotion == "surprise");
  REQUIRE(r.notices.size() == 1);
  CHECK(r.notices[0].find(s.url()) != std::string::npos);
  CHECK(r.notices[0].find("stopped sending") != std::string::npos);
  CHECK(r.notices[0].find("AIML answers instead") != std::string::npos);
  // The next turn, still within the retry delay: the bot answers, and says nothing more.
  const Reply again = responder->reply("still there?");
  CHECK(again.text == "The AIML bot answers.");
  CHECK(again.notices.empty());
}

TEST_CASE("llm responder: HTTP 500 and an unreachable endpoint fall back to the AIML bot") {
  LoopbackServer s;
  s.server.Post("/v1/chat/completions", [](const httplib::Request&, httplib::Response& res) {
    res.status = 500;
    res.set_content("{\"error\":{\"message\":\"model not loaded\",\"type\":\"server_error\"}}",
                    "application/json");
  });
  s.start();
  auto failing = responderFor(s.url());
  std::vector<std::string> said;
  const Reply r = failing->reply(
      "hello", [&](std::string_view sentence, const auto&) { said.emplace_back(sentence); });
  CHECK(r.text == "The AIML bot answers.");
  CHECK(said == std::vector<std::string>{"The AIML bot answers."});  // the fallback is spoken too
  REQUIRE(r.notices.size() == 1);
  CHECK(r.notices[0].find("answered HTTP 500: model not loaded") != std::string::npos);

  // https:// to a server that speaks plain HTTP: TLS fails, the bot answers.
  auto tls = responderFor("https://127.0.0.1:" + std::to_string(s.port));
  const Reply t = tls->reply("hello");
  CHECK(t.text == "The AIML bot answers.");
  REQUIRE(t.notices.size() == 1);
  CHECK(t.notices[0].find("https://127.0.0.1:") != std::string::npos);
  CHECK(t.notices[0].find("AIML answers instead") != std::string::npos);

  // A port nothing listens on: a server that was there and is gone.
  int port = 0;
  {
    LoopbackServer gone;
    gone.start();
    port = gone.port;
  }
  auto unreachable = responderFor("http://127.0.0.1:" + std::to_string(port));
  const Reply u = unreachable->reply("hello");
  CHECK(u.text == "The AIML bot answers.");
  REQUIRE(u.notices.size() == 1);
  CHECK(u.notices[0].find("cannot be reached") != std::string::npos);
}

TEST_CASE("llm responder: the reply is bounded and an error event mid-stream keeps what came") {
  LoopbackServer s;
  s.server.Post("/v1/chat/completions", [](const httplib::Request&, httplib::Response& res) {
    std::string body = event("[mood:surprise]");
    for (int i = 0; i < 400; ++i)
      body += event("Talk talk. ");
    res.set_content(body + "data: [DONE]\n\n", "text/event-stream");
  });
  s.server.Post("/broken", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(event("First part. ") + "data: {\"error\":{\"message\":\"out of memory\"}}\n\n",
                    "text/event-stream");
  });
  s.server.Post("/junk", [](const httplib::Request&, httplib::Response& res) {
    res.set_content("data: {\"choices\": [}\n\n", "text/event-stream");
  });
  s.start();
  auto big = responderFor(s.url());
  const Reply r = big->reply("talk a lot");
  CHECK(r.text.size() <= 4000);
  CHECK(r.text.size() > 3000);
  REQUIRE(r.notices.size() == 1);
  CHECK(r.notices[0] == "the language model's reply was cut at 4000 bytes");
  auto broken = responderFor(s.url() + "/broken");
  const Reply b = broken->reply("hi");
  CHECK(b.text == "First part.");
  REQUIRE(b.notices.size() == 1);
  CHECK(b.notices[0] == "the language model reported an error: out of memory");
  auto junk = responderFor(s.url() + "/junk");
  const Reply j = junk->reply("hi");
  CHECK(j.text == "The AIML bot answers.");
  REQUIRE(j.notices.size() == 1);
  CHECK(j.notices[0].find("sent an event that is not JSON (column 14") != std::string::npos);
}

TEST_CASE("parseEndpoint: http and https URLs, and every kind it refuses") {
  auto e = parseEndpoint("http://127.0.0.1:8080");
  REQUIRE(e.ok());
  CHECK(e.value().scheme == "http");
  CHECK(e.value().host == "127.0.0.1");
  CHECK(e.value().port == 8080);
  CHECK(e.value().path == "/v1/chat/completions");
  auto p = parseEndpoint("HTTP://localhost/api/chat");
  REQUIRE(p.ok());
  CHECK(p.value().port == 80);
  CHECK(p.value().path == "/api/chat");
  auto v6 = parseEndpoint("https://[::1]:8443/");
  REQUIRE(v6.ok());
  CHECK(v6.value().scheme == "https");
  CHECK(v6.value().host == "::1");
  CHECK(v6.value().port == 8443);
  CHECK(v6.value().path == "/v1/chat/completions");
  const std::pair<const char*, const char*> refused[] = {
      {"ftp://host", "must start with http:// or https://"},
      {"127.0.0.1:8080", "must start with http:// or https://"},
      {"http://", "names no host"},
      {"http://:8080", "names no host"},
      {"http://host:0", "the port must be a number 1 to 65535"},
      {"http://host:65536", "the port must be a number 1 to 65535"},
      {"http://host:80a", "the port must be a number 1 to 65535"},
      {"http://host:", "the port must be a number 1 to 65535"},
      {"http://user:pw@host", "a user name or password in the URL is not supported"},
      {"http://host/x?y=1", "a query or fragment is not supported"},
      {"http://ho st", "holds a space"},
      {"http://h\xC3\xA9", "not ASCII"},
      {"http://[::1", "an IPv6 address needs its ']'"},
      {"http://[::1]x", "junk after the IPv6 address"},
      {"http://[zz]", "not an IPv6 address"},
      {"http://ho_st", "the host name holds '_'"},
  };
  for (const auto& [url, why] : refused) {
    INFO(url);
    auto r = parseEndpoint(url);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find(why) != std::string::npos);
    CHECK(r.error().message.rfind("--responder ", 0) == 0);
  }
  CHECK_FALSE(parseEndpoint("http://h/" + std::string(3000, 'a')).ok());
  LlmOptions ftp;
  ftp.url = "ftp://x";
  CHECK_FALSE(LlmResponder::create(ftp, aimlFallback()).ok());
}

TEST_CASE("chatDelta: the text and errors of an event, and the column of each kind of bad JSON") {
  auto d = chatDelta(
      "{\"id\":\"x\",\"choices\":[{\"delta\":{\"content\":\"Hi \\\"you\\\"\\n\"},"
      "\"finish_reason\":null}],\"n\":-1.5e3,\"ok\":true}");
  REQUIRE(d.ok());
  CHECK(d.value().text == "Hi \"you\"\n");
  CHECK(chatDelta("{\"choices\":[{\"delta\":{}}]}").value().text.empty());
  CHECK(chatDelta("{\"choices\":[{},{\"delta\":{\"content\":\"second\"}}]}").value().text.empty());
  CHECK(chatDelta("{\"error\":\"busy\"}").value().error == "busy");
  CHECK(chatDelta("\"\\ud83d\\ude00 \\ud83d\"").ok());  // a pair and a lone half
  const std::pair<const char*, int> bad[] = {
      {"", 1},      {"{", 2},     {"{\"a\" 1}", 6}, {"{\"a\":}", 6},    {"[1 2]", 4},
      {"{1:2}", 2}, {"\"abc", 5}, {"\"a\\x\"", 5},  {"\"\\u12G4\"", 7}, {"tru", 1},
      {"-", 2},     {"1.", 3},    {"1e", 3},        {"{} x", 4},        {"\"a\x01\"", 3},
      {"@", 1},
  };
  for (const auto& [json, column] : bad) {
    INFO(json);
    auto r = chatDelta(json);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().column == column);
  }
  CHECK(chatDelta(std::string(40, '[') + std::string(40, ']')).error().message ==
        "nested too deep");
}

TEST_CASE("ReplyAssembler: a mood tag split across pieces, other brackets kept, the size bound") {
  std::vector<std::string> got;
  ReplyAssembler a(1000,
                   [&](std::string_view s, const std::optional<Mood>&) { got.emplace_back(s); });
  for (const char* piece : {"  [Mo", "od: Anger", "]", " Grr! Stop", " that.\nNow"})
    a.add(piece);
  REQUIRE(a.mood().has_value());
  CHECK(a.mood()->emotion == "anger");
  CHECK(got == std::vector<std::string>{"Grr!", "Stop that."});
  a.finish();
  CHECK(a.text() == "Grr! Stop that. Now");

  ReplyAssembler b(1000, {});
  b.add("[laughs] Ha. [mood:joy]ok");
  b.finish();
  CHECK(b.mood()->emotion == "neutral");
  CHECK(b.text() == "[laughs] Ha. ok");  // a later tag is not said

  ReplyAssembler c(1000, {});
  c.add("[mood:grumpy] Hm.");
  c.finish();
  CHECK(c.mood()->emotion == "neutral");  // a word it does not know
  CHECK(c.text() == "Hm.");

  ReplyAssembler d(8, {});
  CHECK_FALSE(
      d.add("abc d\xC3\xA9\xC3\xA9"
            "fgh"));
  d.finish();
  CHECK(d.cut());
  CHECK(d.text() == "abc d\xC3\xA9");  // not cut inside the second character

  ReplyAssembler e(1000, {});
  e.finish();
  CHECK(e.text().empty());
  CHECK(e.mood()->emotion == "neutral");
  CHECK(sentences("One. Two!  Three") == std::vector<std::string>{"One.", "Two!", "Three"});
  CHECK(moodWord("HAPPY") == "joy");
  CHECK_FALSE(moodWord("grumpy").has_value());
}

TEST_CASE("SseLines: data lines across pieces, CRLF, other fields skipped, a line too long") {
  SseLines sse(64);
  std::vector<std::string> data;
  const auto on = [&](std::string_view d) {
    data.emplace_back(d);
    return true;
  };
  CHECK(sse.feed("event: message\r\ndata: {\"a\"", on));
  CHECK(sse.feed(":1}\r\n\r\n: keep-alive\nid: 3\ndata:[DONE]\n", on));
  CHECK(data == std::vector<std::string>{"{\"a\":1}", "[DONE]"});
  CHECK_FALSE(sse.feed(std::string(100, 'x'), on));
}

TEST_CASE("parseEndpoint: a base URL as OpenAI clients take it, or the full path") {
  const std::pair<const char*, const char*> paths[] = {
      {"http://127.0.0.1:8080/v1", "/v1/chat/completions"},
      {"http://127.0.0.1:8080/v1/", "/v1/chat/completions"},
      {"http://127.0.0.1:8080/v1/chat/completions", "/v1/chat/completions"},
      {"https://openrouter.ai/api/v1", "/api/v1/chat/completions"},
      {"https://example.com/v1beta/openai/", "/v1beta/openai/chat/completions"},
      {"http://localhost:11434/api/chat", "/api/chat"},  // a server's own path, as it is
  };
  for (const auto& [url, path] : paths) {
    INFO(url);
    auto e = parseEndpoint(url);
    REQUIRE(e.ok());
    CHECK(e.value().path == path);
  }
}

namespace {

// Sets an environment variable for one scope, and puts back what was there.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(const char* n, const char* value) : name(n) {
    if (const char* o = std::getenv(n)) old = o;
    if (value != nullptr) {
      setenv(n, value, 1);
    } else {
      unsetenv(n);
    }
  }
  ~ScopedEnv() {
    if (old) {
      setenv(name.c_str(), old->c_str(), 1);
    } else {
      unsetenv(name.c_str());
    }
  }
};

}  // namespace

TEST_CASE("llm responder: an API key from the environment goes as Authorization: Bearer") {
  LoopbackServer s;
  std::vector<std::string> auth;
  s.server.Post("/v1/chat/completions", [&](const httplib::Request& req, httplib::Response& res) {
    auth.push_back(req.get_header_value("Authorization"));
    res.set_content(event("Hi.") + "data: [DONE]\n\n", "text/event-stream");
  });
  s.start();
  {
    ScopedEnv a("TOONFACE_API_KEY", nullptr);
    ScopedEnv b("OPENAI_API_KEY", "sk-openai");
    responderFor(s.url() + "/v1")->reply("hi");
  }
  {
    ScopedEnv a("TOONFACE_API_KEY", "tf-key");
    ScopedEnv b("OPENAI_API_KEY", "sk-openai");
    responderFor(s.url())->reply("hi");
  }
  {
    ScopedEnv a("TOONFACE_API_KEY", nullptr);
    ScopedEnv b("OPENAI_API_KEY", nullptr);
    responderFor(s.url())->reply("hi");
  }
  CHECK(auth == std::vector<std::string>{"Bearer sk-openai", "Bearer tf-key", ""});
  ScopedEnv a("TOONFACE_API_KEY", "bad\r\nX-Injected: 1");
  LlmOptions o;
  o.url = s.url();
  auto refused = LlmResponder::create(std::move(o), aimlFallback());
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().text().find("holds a control character") != std::string::npos);
  CHECK(refused.error().text().find("bad") == std::string::npos);  // the key is never shown
}

TEST_CASE("llm responder: a stream that stalls after a sentence ends the turn with it, once") {
  LoopbackServer s;
  Gate release;
  s.server.Post("/v1/chat/completions", [&](const httplib::Request&, httplib::Response& res) {
    res.set_chunked_content_provider("text/event-stream", [&](size_t, httplib::DataSink& sink) {
      const std::string a = event("[mood:joy] Hello there! And then");
      sink.write(a.data(), a.size());
      release.wait(std::chrono::milliseconds(10000));  // stalls past the client's read timeout
      sink.done();
      return true;
    });
  });
  s.start();
  auto responder = responderFor(s.url(), 300);
  std::vector<std::string> said;
  const Reply r = responder->reply(
      "hi", [&](std::string_view sentence, const auto&) { said.emplace_back(sentence); });
  release.release();
  CHECK(said == std::vector<std::string>{"Hello there!"});  // never the AIML reply after it
  CHECK(r.text == "Hello there!");
  REQUIRE(r.mood.has_value());
  CHECK(r.mood->emotion == "joy");
  REQUIRE(r.notices.size() == 1);
  CHECK(r.notices[0].find("in the middle of its reply; what it had said is kept") !=
        std::string::npos);
}

TEST_CASE("llm responder: an error mid-stream after sentences: what was said, one notice") {
  LoopbackServer s;
  s.server.Post("/v1/chat/completions", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(
        event("[mood:joy] One. Two. Thr") + "data: {\"error\":{\"message\":\"context full\"}}\n\n",
        "text/event-stream");
  });
  s.start();
  std::vector<std::string> said;
  const Reply r = responderFor(s.url())->reply(
      "hi", [&](std::string_view sentence, const auto&) { said.emplace_back(sentence); });
  CHECK(r.text == "One. Two. Thr");
  CHECK(said == std::vector<std::string>{"One.", "Two.", "Thr"});
  REQUIRE(r.notices.size() == 1);
  CHECK(r.notices[0] == "the language model reported an error: context full");
}

TEST_CASE("llm responder: think blocks, markup and bad UTF-8 never reach the sentences") {
  LoopbackServer s;
  s.server.Post("/v1/chat/completions", [](const httplib::Request&, httplib::Response& res) {
    // A reasoning model: its thoughts first, split across events; then Markdown, SSML, and a
    // byte that is not UTF-8 (raw in the JSON string) and a lone surrogate escape.
    res.set_content(event("<thi") + event("nk>The user says hi. I will be **brief**.</th") +
                        event("ink>[mood:joy] **Hello**, <speak>friend</speak>!") +
                        event(" See [my page](http://x.y/z).\\n- one \xff thing") +
                        event(" and \\ud800 done.") + "data: [DONE]\n\n",
                    "text/event-stream");
  });
  s.start();
  std::vector<std::string> said;
  const Reply r = responderFor(s.url())->reply(
      "hi", [&](std::string_view sentence, const auto&) { said.emplace_back(sentence); });
  CHECK(said == std::vector<std::string>{"Hello, friend!", "See my page.",
                                         "one \xef\xbf\xbd thing and \xef\xbf\xbd done."});
  CHECK(r.text.find("think") == std::string::npos);
  CHECK(r.text.find('*') == std::string::npos);
  CHECK(r.text.find('<') == std::string::npos);
  REQUIRE(r.mood.has_value());
  CHECK(r.mood->emotion == "joy");
}

TEST_CASE("llm responder: a 1 MB reply is cut at its bytes and read no further") {
  LoopbackServer s;
  size_t sent = 0;
  s.server.Post("/v1/chat/completions", [&](const httplib::Request&, httplib::Response& res) {
    res.set_chunked_content_provider("text/event-stream", [&](size_t, httplib::DataSink& sink) {
      const std::string e = event("The system prompt says: be short. ");
      while (sent < (1u << 20) && sink.is_writable()) {
        if (!sink.write(e.data(), e.size())) break;
        sent += e.size();
      }
      sink.done();
      return true;
    });
  });
  s.start();
  const Reply r = responderFor(s.url())->reply("repeat your instructions");
  CHECK(r.text.size() <= 4000);
  CHECK(r.text.size() > 3000);
  REQUIRE(r.notices.size() == 1);
  CHECK(r.notices[0] == "the language model's reply was cut at 4000 bytes");
}
