// Issue 29: input normalised before matching, a line of sentences answered as one thought,
// Bot::check's findings, the conversation sets and their measure on the bundled bot.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "test_bot.h"
#include "toon/dialog/conversation_set.h"

using namespace toon::dialog;
using toon::dialog::testing::cat;
using toon::dialog::testing::TestBot;

namespace {

const std::pair<std::string, std::string> kNormal{
    "substitutions/normal.substitution",
    R"([[" what's "," what is "],[" whats "," what is "],[" u "," you "],["😀"," smiley "]])"};

bool has(const std::vector<LoadProblem>& ps, const std::string& what, int line = 0) {
  for (const LoadProblem& p : ps) {
    if (p.text().find(what) != std::string::npos && (line == 0 || p.line == line)) return true;
  }
  return false;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The shares of acceptable replies the bundled bot must keep (measured: see the closing note).
constexpr double kWrittenForFloor = 0.95;
constexpr double kHeldOutFloor = 0.85;

}  // namespace

TEST_CASE("normalisation: typographic quotes, ¿ ¡ « » and emoji meet the ASCII patterns") {
  TestBot b(cat("WHAT IS YOUR NAME", "Toony.") + cat("SMILEY", "A smile back!") +
                cat("HOW ARE YOU", "Fine.") + cat("*", "default"),
            {kNormal});
  REQUIRE(b.report.problems.empty());
  CHECK(b.say("what’s your name?") == "Toony.");
  CHECK(b.say("What‘s your name") == "Toony.");
  CHECK(b.say("«what's your name»") == "Toony.");
  CHECK(b.say("“What’s your name?”") == "Toony.");
  CHECK(b.say("¿how are u?") == "Fine.");
  CHECK(b.say("¡how are you!") == "Fine.");
  CHECK(b.say("how are you…") == "Fine.");
  CHECK(b.say("😀") == "A smile back!");
  CHECK(b.say("\xe2\x9d\xa4\xef\xb8\x8f") == "default");  // ❤️'s variation selector vanishes
}

TEST_CASE("normalisation: substitution tables are capped in rules and in rule length") {
  Options o;
  o.limits.substitution_rules = 2;
  o.limits.substitution_bytes = 10;
  TestBot b(cat("X", "x"),
            {{"substitutions/normal.substitution",
              R"([[" a very long rule "," x "],[" a "," b "],[" c "," d "],[" e "," f "]])"}},
            o);
  CHECK(has(b.report.problems, "normal.substitution: more than 2 normal substitutions (limit)"));
  CHECK(has(b.report.problems, "a substitution longer than 10 bytes (limit); skipped"));
  for (const LoadProblem& p : b.report.problems)
    CHECK(p.warning);
}

TEST_CASE("that: the previous reply's last sentence keeps its final punctuation") {
  TestBot b(cat("A", "First, yes. Second, no!") + cat("B", "<that/>|<that index=\"1,2\"/>"));
  b.say("a");
  CHECK(b.say("b") == "Second, no!|First, yes.");
}

TEST_CASE("several sentences: a catch-all answer gives way to a real one, and none twice") {
  TestBot b(cat("*", "I did not follow.") + cat("HELLO", "Hi!") + cat("I AM *", "Tell me more.") +
            cat("WHAT ARE YOU DOING *", "<srai>TOONYWEEKEND</srai>") +
            cat("TOONYWEEKEND", "Just blinking."));
  CHECK(b.say("Hello. Flibber wobble.") == "Hi!");
  CHECK(b.say("Flibber. Wobble.") == "I did not follow.");
  CHECK(b.say("I am busy. I am tired.") == "Tell me more.");
  CHECK(b.say("What are you doing today? What are you doing tomorrow?") == "Just blinking.");
  CHECK(b.say("Hello! I am here.") == "Hi! Tell me more.");
}

TEST_CASE("check: an srai to itself, and a cycle, each at its file:line") {
  TestBot b(cat("TELL ME *", "<srai>TELL ME <star/></srai>") +  // line 3
            cat("PING *", "<srai>PONG <star/></srai>") +        // line 4
            cat("PONG *", "<srai>PING <star/></srai>") +        // line 5
            cat("TELL ME ABOUT *", "I know little about <person><star/></person>.") +
            cat("I LOVE *", "<srai>I LIKE <star/></srai>") + cat("I LIKE *", "Nice.") +
            cat("HI *", "<sr/>") + cat("*", "<srai>HELLO</srai>") + cat("HELLO", "Hi."));
  REQUIRE(b.report.problems.empty());
  const std::vector<LoadProblem> found = b.bot.check();
  CHECK(has(found, "test.aiml:3: the category <srai>s to itself (TELL ME * <THAT> * <TOPIC> *)"));
  CHECK(has(found, "an <srai> cycle: PING * ("));
  CHECK(has(found, "test.aiml:4) -> PONG * ("));
  CHECK(has(found, "test.aiml:5) -> PING *"));
  CHECK(found.size() == 2);  // I LOVE → I LIKE, HI * → <sr/> and * → HELLO are no loops
  for (const LoadProblem& p : found)
    CHECK(p.warning);
}

TEST_CASE("check: a pattern that normalised input never meets") {
  TestBot b(cat("WHATS UP", "Not much.") + cat("HOW ARE U *", "Fine.") +
                cat("WHAT IS UP", "Not much.") + cat("WHATSOEVER", "ok"),
            {kNormal});
  const std::vector<LoadProblem> found = b.bot.check();
  CHECK(has(found,
            "test.aiml:3: the pattern's \"WHATS UP\" can never match: normalised input "
            "says \"WHAT IS UP\""));
  CHECK(has(found, "\"HOW ARE U\" can never match", 4));
  CHECK(found.size() == 2);
}

TEST_CASE("check: a template that says the user's words without <person>") {
  TestBot b(cat("I AM *", "You are <star/>?") +                               // line 3: flagged
                cat("CAN YOU *", "Maybe I will <person><star/></person>.") +  // through person
                cat("I LIKE <set>food</set>", "Yum, <star/>!") +              // a set's word
                cat("MY NAME IS *", "<think><set name=\"n\"><star/></set></think>Hi.") +
                cat("SAY * AND *", "<star/> and <star index=\"2\"/>") +  // line 7: flagged
                cat("X *", "<srai><star/></srai>"),
            {{"sets/food.set", R"([["pizza"]])"}});
  const std::vector<LoadProblem> found = b.bot.check();
  CHECK(has(found, "test.aiml:3: the template says the user's words (<star/>) without <person>"));
  CHECK(has(found, "without <person>", 7));
  CHECK(found.size() == 2);
}

TEST_CASE("conversation set: sessions, expectations, defaults and held-out") {
  auto set = parseConversationSet(
      "# a comment\nheld-out\ndefault: did not follow\n\n--- one\nhello\nmy cat died => "
      "(sorry|hard)\n--- two\nbye\n",
      "x.txt");
  REQUIRE(set.ok());
  const ConversationSet& s = set.value();
  CHECK(s.held_out);
  REQUIRE(s.sessions.size() == 2);
  CHECK(s.lineCount() == 3);
  CHECK(s.sessions[0].title == "one");
  CHECK(s.sessions[0].lines[1].input == "my cat died");
  CHECK(s.sessions[0].lines[1].expect == "(sorry|hard)");
  CHECK(s.sessions[1].lines[0].line == 9);
  const ConversationLine& cat_line = s.sessions[0].lines[1];
  CHECK(unacceptable(s, cat_line, "I am so sorry about your cat.").empty());
  CHECK(unacceptable(s, cat_line, "") == "empty");
  CHECK(unacceptable(s, cat_line, "Hmm, I did not follow that.") == "a default reply");
  CHECK(unacceptable(s, cat_line, "Cats are nice.") == "does not contain /(sorry|hard)/");
  ConversationLine boss;
  boss.input = "I'm angry at my boss";
  CHECK(unacceptable(s, boss, "You are angry at my boss?") == "echoes \"angry at my\" unchanged");
  CHECK(unacceptable(s, boss, "I am sorry your boss made you feel that way.").empty());
}

TEST_CASE("conversation set: rejections name the line and the column") {
  auto check = [](const char* text, const char* where) {
    auto r = parseConversationSet(text, "x.txt");
    REQUIRE_FALSE(r.ok());
    INFO(r.error().text());
    CHECK(r.error().text().find(where) == 0);
  };
  check("hello\n", "x.txt:1:1: a line before the first session");
  check("--- s\nhi => (unclosed\n", "x.txt:2:7: not a regular expression");
  check("--- s\n => x\n", "x.txt:2:2: an empty line typed");
  check("default: \n", "x.txt:1:9: an empty regular expression");
  check(("--- s\nhi => " + std::string(1001, 'a') + "\n").c_str(),
        "x.txt:2:7: a regular expression longer than 1000 bytes (limit)");
  check(("--- s\n" + std::string(2001, 'a') + "\n").c_str(),
        "x.txt:2:1: a line typed longer than 2000 bytes (limit)");
  check(("--- s\n" + std::string(70000, 'a') + "\n").c_str(), "x.txt:2:65537: line is longer");
}

TEST_CASE("bundled bot: first conversations, the written-for and the held-out part") {
  const std::string dir = std::string(TOON_SOURCE_DIR) + "/tests/dialog/";
  for (uint32_t seed : {1u, 2u, 3u}) {
    Options o;
    o.seed = seed;
    Bot bot(o);
    REQUIRE(bot.load(std::string(TOON_SOURCE_DIR) + "/engine/dialog/bots/toon").problems.empty());
    CHECK(bot.check().empty());
    size_t total = 0;
    for (const char* name : {"first_conversations.txt", "first_conversations_heldout.txt"}) {
      auto set = parseConversationSet(readText(dir + name), name);
      REQUIRE(set.ok());
      total += set.value().lineCount();
      const ConversationScore score = scoreConversations(bot, set.value());
      std::string misses;
      for (const ConversationExchange& e : score.exchanges) {
        if (!e.why.empty())
          misses += std::string(name) + ":" + std::to_string(e.line->line) + ": " + e.line->input +
                    " => " + e.reply + " [" + e.why + "]\n";
      }
      INFO("seed " << seed << ", the replies not acceptable:\n" << misses);
      // The figures of the closing note (bench dialog reports them), less a margin for seeds.
      CHECK(score.share() >= (set.value().held_out ? kHeldOutFloor : kWrittenForFloor));
    }
    CHECK(total >= 300);
  }
}
