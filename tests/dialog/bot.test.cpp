// The AIML interpreter, element by element and rule by rule, from the AIML 1.0.1 and 2.0 specs.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/dialog/bot.h"

#include <doctest/doctest.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>

#include "test_bot.h"

using namespace toon::dialog;
using namespace toon::dialog::testing;
namespace fs = std::filesystem;

TEST_CASE("match: exact words, case and punctuation aside") {
  TestBot b(cat("HELLO THERE", "hi"));
  CHECK(b.report.problems.empty());
  CHECK(b.say("Hello there!") == "hi");
  CHECK(b.say("hello, THERE") == "hi");
  CHECK(b.say("hello") == "");
}

TEST_CASE("match: priority $WORD > # > _ > word > <set> > ^ > * (the spec's order)") {
  TestBot b(cat("$HELLO *", "dollar") + cat("HELLO #", "hash") + cat("HELLO _", "under") +
                cat("HELLO WORLD", "word") + cat("HELLO <set>planet</set>", "set") +
                cat("HELLO ^", "caret") + cat("HELLO *", "star"),
            {{"sets/planet.set", R"([["world"],["mars"]])"}});
  CHECK(b.say("hello world") == "dollar");
}

TEST_CASE("match: each priority level beats the ones below it") {
  TestBot hash(cat("HELLO #", "hash") + cat("HELLO _", "under") + cat("HELLO WORLD", "word"));
  CHECK(hash.say("hello world") == "hash");
  TestBot under(cat("HELLO _", "under") + cat("HELLO WORLD", "word"));
  CHECK(under.say("hello world") == "under");
  TestBot word(cat("HELLO WORLD", "word") + cat("HELLO <set>planet</set>", "set"),
               {{"sets/planet.set", R"([["world"]])"}});
  CHECK(word.say("hello world") == "word");
  TestBot set(cat("HELLO <set>planet</set>", "set <star/>") + cat("HELLO ^", "caret"),
              {{"sets/planet.set", R"([["world"]])"}});
  CHECK(set.say("hello world") == "set world");
  CHECK(set.say("hello moon") == "caret");
  TestBot caret(cat("HELLO ^", "caret") + cat("HELLO *", "star"));
  CHECK(caret.say("hello world") == "caret");
}

TEST_CASE("match: # and ^ match zero words, _ and * need one") {
  TestBot b(cat("HI #", "hash[<star/>]") + cat("YO ^", "caret[<star/>]") + cat("HEY *", "star") +
            cat("HEY", "bare"));
  CHECK(b.say("hi") == "hash[]");
  CHECK(b.say("yo") == "caret[]");
  CHECK(b.say("hey") == "bare");
  CHECK(b.say("hey you") == "star");
}

TEST_CASE("match: $WORD outranks _ at its position, and _ outranks plain words") {
  TestBot b(cat("$WHO IS MIKE", "priority") + cat("_ MIKE", "under") + cat("WHO IS MIKE", "plain"));
  CHECK(b.say("who is mike") == "priority");
  TestBot c(cat("_ MIKE", "under") + cat("WHO IS MIKE", "plain"));
  CHECK(c.say("who is mike") == "under");
}

TEST_CASE("match: adjacent wildcards are shortest first, and stars index the input's wildcards") {
  TestBot b(cat("* *", "[<star/>][<star index=\"2\"/>]") +
            cat("A * C * E", "<star index=\"2\"/>,<star/>"));
  CHECK(b.say("1 2 3") == "[1][2 3]");
  CHECK(b.say("a b c d e") == "d,b");
}

TEST_CASE("match: a <set> takes its longest phrase and <star/> returns it") {
  TestBot b(cat("I LIKE <set>food</set>", "food: <star/>") + cat("I LIKE *", "other: <star/>"),
            {{"sets/food.set", R"([["ice"],["ice","cream"],["pizza"]])"}});
  CHECK(b.say("I like ice cream") == "food: ice cream");
  CHECK(b.say("I like pizza") == "food: pizza");
  CHECK(b.say("I like rain") == "other: rain");
}

TEST_CASE("match: the built-in number set and <bot name> in patterns") {
  TestBot b(cat("I AM <set>number</set> YEARS OLD", "<star/> it is") +
                cat("ARE YOU <bot name=\"name\"/>", "yes"),
            {{"system/test.properties", R"([["name","Toony Tune"]])"}});
  CHECK(b.say("I am 7 years old") == "7 it is");
  CHECK(b.say("are you toony tune") == "yes");
}

TEST_CASE("match: <that> is the last sentence of the previous reply") {
  TestBot b(cat("KNOCK KNOCK", "Hello. Who is there?") + cat("*", "<star/> who?", "WHO IS THERE") +
            cat("*", "default"));
  CHECK(b.say("knock knock") == "Hello. Who is there?");
  CHECK(b.say("Boo") == "Boo who?");
  CHECK(b.say("Boo") == "default");
}

TEST_CASE("match: <topic>, as an element around categories and inside one") {
  TestBot b(cat("GO", "<think><set name=\"topic\">CATS</set></think>ok") + "<topic name=\"CATS\">" +
            cat("TELL ME MORE", "cats purr") + "</topic>" +
            "<category><pattern>WHAT</pattern><topic>CATS</topic><template>cats it is, "
            "<topicstar/></template></category>" +
            cat("TELL ME MORE", "about what?"));
  CHECK(b.say("tell me more") == "about what?");
  CHECK(b.say("go") == "ok");
  CHECK(b.say("tell me more") == "cats purr");
  CHECK(b.say("what") == "cats it is,");
}

TEST_CASE("input: normal substitutions, then sentences answered in turn") {
  TestBot b(cat("I AM HAPPY", "glad") + cat("HOW ARE YOU", "fine"),
            {{"substitutions/normal.substitution", R"([[" i'm ", " i am "]])"}});
  CHECK(b.say("I'm happy. How are you?") == "glad fine");
}

TEST_CASE("template: srai, sr and the srai depth limit") {
  TestBot b(cat("HI", "hello!") + cat("HOWDY *", "<sr/>") + cat("HEY", "<srai>HI</srai>") +
            cat("LOOP", "<srai>LOOP</srai>"));
  CHECK(b.say("hey") == "hello!");
  CHECK(b.say("howdy hi") == "hello!");
  const Reply r = b.bot.respond(b.session, "loop");
  CHECK(r.text.empty());
  REQUIRE_FALSE(r.notices.empty());
  CHECK(r.notices[0].find("limit") != std::string::npos);
}

TEST_CASE("template: set and get, predicates and local variables, and think") {
  TestBot b(cat("MY NAME IS *",
                "<think><set name=\"name\"><star/></set></think>Hi <get name=\"name\"/>") +
            cat("WHO AM I", "<get name=\"name\"/>") +
            cat("LOCAL", "<think><set var=\"x\">1</set></think><get var=\"x\"/>") +
            cat("LOCAL2", "[<get var=\"x\"/>]"));
  CHECK(b.say("who am i") == "unknown");
  CHECK(b.say("my name is Sam") == "Hi Sam");
  CHECK(b.say("who am i") == "Sam");
  CHECK(b.say("local") == "1");
  CHECK(b.say("local2") == "[unknown]");
}

TEST_CASE("template: attributes written as child elements (AIML 2.0)") {
  TestBot b(
      cat("SET *",
          "<think><set><name>color</name><star/></set></think><get><name>color</name></get>") +
      cat("SECOND * *", "<star><index>2</index></star>"));
  CHECK(b.say("set red") == "red");
  CHECK(b.say("second a b") == "b");
}

TEST_CASE("template: random picks one item") {
  TestBot b(cat("PICK", "<random><li>a</li><li>b</li><li>c</li></random>"));
  std::set<std::string> seen;
  for (int i = 0; i < 60; ++i)
    seen.insert(b.say("pick"));
  CHECK(seen == std::set<std::string>{"a", "b", "c"});
}

TEST_CASE("template: condition, all three forms, and loop") {
  TestBot b(
      cat("SETMOOD *", "<think><set name=\"mood\"><star/></set></think>") +
      cat("ONE", "<condition name=\"mood\" value=\"happy\">yay</condition>") +
      cat("TWO",
          "<condition name=\"mood\"><li value=\"happy\">yay</li><li "
          "value=\"sad\">oh</li><li>hm</li></condition>") +
      cat("THREE",
          "<condition><li name=\"mood\" value=\"sad\">oh</li><li name=\"mood\" "
          "value=\"*\">bound</li><li>free</li></condition>") +
      cat("COUNT",
          "<think><set var=\"n\">a</set></think><condition var=\"n\"><li value=\"a a a\">done</li>"
          "<li><think><set var=\"n\"><get var=\"n\"/> a</set></think><loop/></li></condition>") +
      cat("FOREVER",
          "<condition name=\"x\"><li value=\"never\">no</li><li>.<loop/></li></condition>"));
  CHECK(b.say("three") == "free");
  b.say("setmood happy");
  CHECK(b.say("one") == "yay");
  CHECK(b.say("two") == "yay");
  CHECK(b.say("three") == "bound");
  b.say("setmood sad");
  CHECK(b.say("one") == "");
  CHECK(b.say("two") == "oh");
  CHECK(b.say("three") == "oh");
  b.say("setmood meh");
  CHECK(b.say("two") == "hm");
  CHECK(b.say("count") == "done");
  const Reply r = b.bot.respond(b.session, "forever");
  REQUIRE_FALSE(r.notices.empty());
  CHECK(r.notices[0].find("looped") != std::string::npos);
}

TEST_CASE("template: person, person2 and gender apply their substitution files") {
  TestBot b(cat("SAY *", "<person/>|<person2><star/></person2>|<gender>he said</gender>"),
            {{"substitutions/person.substitution",
              R"([[" i ", " you "],[" you ", " me "],[" am ", " are "]])"},
             {"substitutions/person2.substitution", R"([[" i ", " he or she "]])"},
             {"substitutions/gender.substitution", R"([[" he ", " she "]])"}});
  CHECK(b.say("say i am you") == "you are me|he or she am you|she said");
}

TEST_CASE("template: case and word elements") {
  TestBot b(
      cat("CASE *",
          "<uppercase><star/></uppercase>|<lowercase>ÉCOLE Ab</lowercase>|<formal><star/></formal>|"
          "<sentence>hello there</sentence>|<explode><star/></explode>|<first><star/></first>|"
          "<rest><star/></rest>|<rest>one</rest>"));
  CHECK(b.say("case big cat") == "BIG CAT|école ab|Big Cat|Hello there|b i g c a t|big|cat|NIL");
}

TEST_CASE("template: normalize, denormalize and map with the built-in maps") {
  TestBot b(cat("N", "<normalize>isn't</normalize>|<denormalize>is not</denormalize>") +
                cat("M *",
                    "<map name=\"capital\"><star/></map>|<map name=\"successor\">41</map>|"
                    "<map name=\"plural\">pony</map>|<map name=\"singular\">boxes</map>|<map "
                    "name=\"capital\">atlantis</map>"),
            {{"substitutions/normal.substitution", R"([["isn't", "is not"]])"},
             {"substitutions/denormal.substitution", R"([["is not", "isn't"]])"},
             {"maps/capital.map", R"([["france","Paris"]])"}});
  CHECK(b.say("n") == "is not|isn't");
  CHECK(b.say("m france") == "Paris|42|ponies|box|unknown");
}

TEST_CASE("template: bot properties, size, version, id, program, vocabulary, date and interval") {
  TestBot b(cat("INFO",
                "<bot name=\"name\"/>|<bot name=\"nothing\"/>|<size/>|<id/>|<date format=\"%Y\"/>|"
                "<date jformat=\"yyyy\"/>|<interval format=\"%Y-%m-%d\" "
                "style=\"days\"><from>2026-01-01</from>"
                "<to>2026-01-31</to></interval>"),
            {{"system/b.properties", R"([["name","Toony"]])"}});
  CHECK(b.say("info") == "Toony|unknown|1|toonface-user|2026|2026|30");
}

TEST_CASE("template: input, request, response and that give the history") {
  TestBot b(
      cat("A", "first. second") +
      cat("B *",
          "<input index=\"2\"/>|<request index=\"1\"/>|<response/>|<that/>|<that index=\"1,2\"/>"));
  b.say("a");
  CHECK(b.say("b x. ") == "a|a|first. second|second|first.");
}

TEST_CASE("template: learn adds categories in memory, with eval evaluated at once") {
  TestBot b(cat("TEACH * IS *",
                "<learn><category><pattern>WHAT IS <eval><star/></eval></pattern>"
                "<template><eval><star index=\"2\"/></eval></template></category></learn>learned"));
  CHECK(b.say("what is toonface") == "");
  CHECK(b.say("teach toonface is a face engine") == "learned");
  CHECK(b.say("what is toonface") == "a face engine");
}

TEST_CASE("template: system, javascript, sraix and learnf are refused once each, never run") {
  TestBot b(
      cat("RUN",
          "<system>touch /tmp/toonface-should-not-exist</system><javascript>1</javascript>"
          "<sraix>hello</sraix>ok") +
      cat("LEARNF",
          "<learnf><category><pattern>X</pattern><template>y</template></category></learnf>done"));
  const Reply r = b.bot.respond(b.session, "run");
  CHECK(r.text == "ok");
  CHECK(r.notices.size() == 3);
  CHECK_FALSE(fs::exists("/tmp/toonface-should-not-exist"));
  CHECK(b.bot.respond(b.session, "run").notices.empty());
  const Reply l = b.bot.respond(b.session, "learnf");
  CHECK(l.text == "done");
  REQUIRE(l.notices.size() == 1);
  CHECK(l.notices[0].find("learnf") != std::string::npos);
}

TEST_CASE("template: learnf writes only inside the named folder when enabled") {
  const fs::path folder =
      fs::temp_directory_path() / ("toonface-learnf-" + std::to_string(getpid()));
  fs::create_directories(folder);
  Options o;
  o.learnf_folder = folder.string();
  TestBot b(cat("LEARNF",
                "<learnf><category><pattern>PING</pattern><template>pong</template></category></"
                "learnf>ok"),
            {}, o);
  CHECK(b.say("learnf") == "ok");
  CHECK(b.say("ping") == "pong");
  CHECK(fs::exists(folder / "learnf.aiml"));
  Bot reloaded;
  reloaded.load((folder / "learnf.aiml").string());
  Session s;
  CHECK(reloaded.respond(s, "ping").text == "pong");
  fs::remove_all(folder);
}

TEST_CASE("oob: <emotion> gives the reply a mood and is not spoken") {
  TestBot b(cat("YAY", "Hooray!<oob><emotion intensity=\"0.8\">JOY</emotion></oob>") +
            cat("HM", "Hm."));
  const Reply r = b.bot.respond(b.session, "yay");
  CHECK(r.text == "Hooray!");
  REQUIRE(r.mood.has_value());
  CHECK(r.mood->emotion == "joy");
  CHECK(r.mood->intensity == doctest::Approx(0.8));
  CHECK_FALSE(b.bot.respond(b.session, "hm").mood.has_value());
}

TEST_CASE("load: a malformed file reports file:line and the rest still loads") {
  TestBot b(cat("OK", "fine"),
            {{"aiml/broken.aiml",
              "<aiml>\n<category><pattern>X</pattern>\n<template>oops</category>\n</aiml>"}});
  REQUIRE(b.report.problems.size() == 1);
  CHECK(b.report.problems[0].text().find("broken.aiml:3") != std::string::npos);
  CHECK(b.say("ok") == "fine");
}

TEST_CASE("load: a later category with the same path replaces the earlier one") {
  TestBot b(cat("SAME", "first") + cat("SAME", "second"));
  CHECK(b.report.duplicates == 1);
  CHECK(b.bot.categoryCount() == 1);
  CHECK(b.say("same") == "second");
}

TEST_CASE("limits: long input is cut, junk and UTF-8 are safe, long replies are cut") {
  Options o;
  o.limits.reply_bytes = 20;
  TestBot b(cat("*", "<star/> <star/> <star/>"), {}, o);
  const Reply r = b.bot.respond(b.session, std::string(5000, 'a'));
  CHECK(r.text.size() <= 20);
  CHECK(r.notices.size() == 2);
  CHECK_FALSE(b.say("\xff\xfe\x01 bin\xc3 ary").empty());
  CHECK(b.say("héllo wörld") == "héllo wörld héllo");
}

TEST_CASE("template: thatstar, and a that with wildcards") {
  TestBot b(cat("ASK", "What is your favourite colour, friend?") +
            cat("*", "So <star/> it is, not <thatstar/>.", "WHAT IS YOUR FAVOURITE *"));
  b.say("ask");
  CHECK(b.say("blue") == "So blue it is, not colour friend.");
}

TEST_CASE("template: version, program, vocabulary, gossip, eval and unknown elements") {
  TestBot b(cat(
      "META",
      "<version/>|<program/>|<vocabulary/>|<gossip>x</gossip>|<eval>e</eval>|a<br/>b|<b>bold</b>"));
  CHECK(b.say("meta") == "0.1|toonface AIML 2.0 interpreter 0.1|1||e|a b|bold");
}

TEST_CASE("load: namespaced AIML and the sentence-splitters property") {
  TestBot b("", {{"ns.aiml",
                  "<aiml:aiml xmlns:aiml=\"http://alicebot.org/2001/AIML-1.0.1\"><aiml:category>"
                  "<aiml:pattern>NS</aiml:pattern><aiml:template>namespaced</aiml:template>"
                  "</aiml:category></aiml:aiml>"},
                 {"system/p.properties", R"([["sentence-splitters", ";"]])"}});
  const std::string both =
      "<aiml><category><pattern>A</pattern><template>1</template></category>"
      "<category><pattern>B</pattern><template>2</template></category></aiml>";
  b.bot.loadText(both, "both.aiml");
  CHECK(b.say("ns") == "namespaced");
  CHECK(b.say("a; b") == "1 2");
  CHECK(b.say("a. b") == "");  // '.' no longer splits: "A B" matches nothing
}

TEST_CASE("template: learn with wildcards and punctuation in the learned pattern") {
  TestBot b(cat("REMEMBER *",
                "<learn><category><pattern>WHO LIKES * <eval><star/></eval>?</pattern>"
                "<template><star/> does</template></category></learn>ok"));
  CHECK(b.say("remember cheese") == "ok");
  CHECK(b.say("who likes tasty cheese") == "tasty does");
}

TEST_CASE("template: gender, person and person2 swap indented content as the one-line form") {
  // The substitutions' rules are written with single spaces (" he "); the content's newlines
  // and indentation must not hide the words from them.
  TestBot b(cat("G *",
                "<gender>\n  <star/>\n</gender>|<person>\n  <star/>\n</person>|"
                "<person2>\n\t<star/> \n</person2>|<gender><star/></gender>"),
            {{"substitutions/gender.substitution", R"([[" he ", " she "]])"},
             {"substitutions/person.substitution", R"([[" he ", " you "]])"},
             {"substitutions/person2.substitution", R"([[" he ", " him "]])"}});
  CHECK(b.say("g he") == "she|you|him|she");
}

TEST_CASE("template: condition values are patterns (AIML 1.0.1), in every form") {
  TestBot b(
      cat("T *", "<think><set name=\"t\"><star/></set></think>") +
      cat("ATTR", "<condition name=\"t\" value=\"MATCH *\">yes</condition>") +
      cat("LI", "<condition name=\"t\"><li value=\"MATCH *\">yes</li><li>no</li></condition>") +
      cat("EACH", "<condition><li name=\"t\" value=\"* THIS\">ends</li><li>no</li></condition>") +
      cat("HASH", "<condition name=\"t\" value=\"match # this\">hash</condition>") +
      cat("UNDER", "<condition name=\"t\" value=\"_ this\">under</condition>"));
  b.say("t match this");
  CHECK(b.say("attr") == "yes");
  CHECK(b.say("li") == "yes");
  CHECK(b.say("each") == "ends");
  CHECK(b.say("hash") == "hash");
  CHECK(b.say("under") == "under");
  b.say("t Match, this!");  // case and punctuation aside, as in patterns
  CHECK(b.say("attr") == "yes");
  b.say("t match");
  CHECK(b.say("attr") == "");  // * needs a word
  CHECK(b.say("li") == "no");
  CHECK(b.say("hash") == "");
  b.say("t other thing");
  CHECK(b.say("each") == "no");
  CHECK(b.say("under") == "");
}

namespace {

// TZ=UTC for the duration of a test, so dates read the same on any machine.
struct Utc {
  Utc() {
    setenv("TZ", "UTC", 1);
    tzset();
  }
};

}  // namespace

TEST_CASE("template: jformat letters are runs, one field each (Java SimpleDateFormat)") {
  Utc utc;
  Options o;
  o.now = 1797336000;  // Tuesday 2026-12-15 12:00 UTC
  TestBot b(cat("D",
                "<date jformat=\"MMMMMMMMM dd yyyy\"/>|<date jformat=\"MMM d, yy\"/>|"
                "<date jformat=\"EEEE EEE HH:mm:ss a hh\"/>|<date jformat=\"M/d/yyyy\"/>|"
                "<date jformat=\"h 'o''clock' 'at' yyyy\"/>"),
            {}, o);
  CHECK(b.say("d") ==
        "December 15 2026|Dec 15, 26|Tuesday Tue 12:00:00 PM 12|12/15/2026|12 o'clock at 2026");
}

TEST_CASE("template: interval reads with format or jformat, whichever can, preferring format") {
  Utc utc;
  TestBot b(
      // A jformat strptime cannot read (milliseconds), beside a format that works.
      cat("UNREADABLE",
          "<interval jformat=\"yyyy-MM-dd'T'HH:mm:ss.SSS\" format=\"%Y-%m-%d\"><from>2026-01-01"
          "</from><to>2026-01-31</to></interval>") +
      // Only a jformat, with month names.
      cat("JAVA",
          "<interval jformat=\"MMMM d, yyyy\"><from>January 1, 2026</from><to>March 1, 2026</to>"
          "</interval>") +
      // Both read it, differently: format wins, as it does in <date>.
      cat("BOTH",
          "<interval format=\"%d/%m/%Y\" jformat=\"MM/dd/yyyy\"><from>02/03/2026</from>"
          "<to>03/03/2026</to></interval>|<date format=\"%Y\" jformat=\"yy\"/>"));
  CHECK(b.say("unreadable") == "30");
  CHECK(b.say("java") == "59");
  CHECK(b.say("both") == "1|2026");
}

TEST_CASE("template: interval counts calendar months and years") {
  auto interval = [](const std::string& style, const std::string& from, const std::string& to) {
    return "<interval format=\"%Y-%m-%d\" style=\"" + style + "\"><from>" + from + "</from><to>" +
           to + "</to></interval>";
  };
  TestBot b(cat("I", interval("months", "2023-01-01", "2023-07-01") + "|" +
                         interval("years", "2020-03-01", "2021-03-01") + "|" +
                         interval("months", "2023-07-01", "2023-02-15") + "|" +
                         interval("months", "2023-01-31", "2023-02-28") + "|" +
                         interval("years", "2020-02-29", "2024-02-28") + "|" +
                         interval("years", "2024-02-29", "2020-02-29") + "|" +
                         interval("days", "2023-03-01", "2023-04-01") + "|" +
                         interval("weeks", "2023-04-01", "2023-03-01")));
  CHECK(b.say("i") == "6|1|-4|0|3|-4|31|-4");
}

TEST_CASE("load: <set name> patterns, the number set and Unicode spaces match") {
  TestBot b(cat("I AM <set name=\"number\"/> YEARS OLD", "<star/> years") +
            cat("HELLO\u00a0WORLD", "hi") + cat("WIDE\u3000SPACE\u200b", "wide"));
  CHECK(b.report.problems.empty());
  CHECK(b.say("I am 7 years old") == "7 years");
  CHECK(b.say("hello world") == "hi");
  CHECK(b.say("hello\u00a0world") == "hi");
  CHECK(b.say("wide space") == "wide");
}

TEST_CASE("load: a pattern that can never match is a problem at file:line") {
  TestBot b(cat("OK", "fine") + cat("I LIKE <set>nosuchset</set>", "x") +
            "<category><pattern>A <set></set></pattern><template>y</template></category>\n");
  REQUIRE(b.report.problems.size() == 2);
  CHECK(b.report.problems[0].text().find("test.aiml:4") != std::string::npos);
  CHECK(b.report.problems[0].text().find("nosuchset") != std::string::npos);
  CHECK(b.report.problems[1].text().find("test.aiml:5") != std::string::npos);
  CHECK(b.say("ok") == "fine");
}

TEST_CASE("template: request and response count back from the previous one, as Program AB") {
  // Program AB adds the request and the response to their histories after answering, so index 1
  // is the previous request; <that/> is the previous reply's last sentence with the '.', '!' or
  // '?' that ended it (Program AB's sentenceSplit drops them; issue 29: a sentence said back keeps
  // its punctuation).
  TestBot b(cat("A", "First, yes. Second, no!") +
            cat("B *",
                "<request/>|<request index=\"2\"/>|<response/>|<response index=\"2\"/>|<that/>|"
                "<input/>") +
            cat("C", "<request/>|<request index=\"2\"/>|<response index=\"2\"/>"));
  b.say("a");
  CHECK(b.say("b x") == "a||First, yes. Second, no!||Second, no!|b x");
  CHECK(b.say("c") == "b x|a|First, yes. Second, no!");
}
