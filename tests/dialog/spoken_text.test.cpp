// SpokenText: what of a language model's streamed text is spoken and shown — no reasoning, no
// markup, no invalid UTF-8 — whatever pieces it comes in.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "toon/dialog/chat_stream.h"

using namespace toon::dialog;

namespace {

// The clean text of `raw`, fed whole and then in pieces of every size from 1 to 7: all the same.
std::string spoken(const std::string& raw) {
  SpokenText whole;
  std::string once = whole.add(raw);
  once += whole.finish();
  for (size_t step = 1; step <= 7; ++step) {
    SpokenText t;
    std::string out;
    for (size_t at = 0; at < raw.size(); at += step)
      out += t.add(std::string_view(raw).substr(at, step));
    out += t.finish();
    INFO("pieces of " << step << " bytes: " << raw);
    CHECK(out == once);
  }
  return once;
}

}  // namespace

TEST_CASE("spoken text: a reasoning model's <think> block is dropped, closed or not") {
  CHECK(spoken("<think>The user greets me. I should greet back.</think>Hello there!") ==
        "Hello there!");
  CHECK(spoken("<THINK>hmm</Think> Hi.") == " Hi.");
  CHECK(spoken("Hi. <think>and then it never ends") == "Hi. ");
  CHECK(spoken("[mood:joy] <think>x</think>Yes.") == "[mood:joy] Yes.");
  CHECK(spoken("<thinking>Plan: be kind.</thinking>Of course!") == "Of course!");
}

TEST_CASE("spoken text: HTML and SSML tags go, the words between them stay") {
  CHECK(spoken("<speak>Hello <break time=\"1s\"/>world</speak>") == "Hello world");
  CHECK(spoken("one<br>two") == "one two");
  CHECK(spoken("a <b>bold</b> move") == "a bold move");
  CHECK(spoken("3 < 4 and 5 > 2") == "3 < 4 and 5 > 2");  // comparisons are no tags
}

TEST_CASE("spoken text: Markdown marks go: emphasis, code, headings, bullets, links") {
  CHECK(spoken("**Great** news, *really*!") == "Great news, really!");
  CHECK(spoken("# Title\nSome `code` here.") == "Title\nSome code here.");
  CHECK(spoken("Two things:\n- one\n- two\n* three") == "Two things:\none\ntwo\nthree");
  CHECK(spoken("See [the docs](https://example.com/x) now.") == "See the docs now.");
  CHECK(spoken("~~old~~ new __bold__ snake_case -5 degrees") ==
        "old new bold snake_case -5 degrees");
  CHECK(spoken("> quoted\nplain") == "quoted\nplain");
  CHECK(spoken("[mood:sad] Oh no.") == "[mood:sad] Oh no.");
}

TEST_CASE("spoken text: invalid UTF-8 becomes U+FFFD, a character cut between pieces is kept") {
  CHECK(spoken("caf\xc3\xa9") == "caf\xc3\xa9");
  CHECK(spoken("bad \xff byte") == "bad \xef\xbf\xbd byte");
  CHECK(spoken("cut \xc3") == "cut \xef\xbf\xbd");
  CHECK(spoken("\xed\xa0\x80 surrogate") ==
        "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd surrogate");  // not UTF-8: each byte replaced
  CHECK(spoken("c1 \xc2\x9b control") == "c1  control");
  SpokenText t;
  CHECK(t.add("\xf0\x9f") == "");  // 👍, its first half
  CHECK(t.add("\x91\x8d ok") == "\xf0\x9f\x91\x8d ok");
}

TEST_CASE("reply assembler: the sentences handed on are clean, and make up the text") {
  std::vector<std::string> said;
  ReplyAssembler r(4000,
                   [&](std::string_view s, const std::optional<Mood>&) { said.emplace_back(s); });
  for (const char* piece : {"<thi", "nk>I should be nice.</th", "ink>[mood:joy] **Hel", "lo**! ",
                            "Here is `a` <b>list</b>:\n- one\n", "- two\xff"})
    r.add(piece);
  r.finish();
  REQUIRE(r.mood().has_value());
  CHECK(r.mood()->emotion == "joy");
  CHECK(said == std::vector<std::string>{"Hello!", "Here is a list:", "one", "two\xef\xbf\xbd"});
  CHECK(r.text() == "Hello! Here is a list: one two\xef\xbf\xbd");
}
