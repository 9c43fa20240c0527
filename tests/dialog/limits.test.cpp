// Untrusted AIML and users against the interpreter's bounds: every limit gives a notice and a
// reply (or a load problem), never a hang, a crash or unbounded memory.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_bot.h"
#include "toon/dialog/bot.h"

using namespace toon::dialog;
using namespace toon::dialog::testing;
namespace fs = std::filesystem;

namespace {

bool noticed(const Reply& r, const std::string& what) {
  return std::any_of(r.notices.begin(), r.notices.end(),
                     [&](const std::string& n) { return n.find(what) != std::string::npos; });
}

bool problem(const LoadReport& r, const std::string& file, const std::string& what) {
  return std::any_of(r.problems.begin(), r.problems.end(), [&](const LoadProblem& p) {
    return p.text().find(file) != std::string::npos && p.text().find(what) != std::string::npos;
  });
}

}  // namespace

TEST_CASE("limits: a <loop/> that doubles a variable stops at the value cap") {
  // The 327-byte bot that passed 2 GB in 60 s: x doubles on each of 100 passes.
  TestBot b(cat("GO",
                "<think><set var=\"x\">ab</set></think><condition var=\"y\"><li value=\"stop\">"
                "done</li><li><think><set var=\"x\"><get var=\"x\"/><get var=\"x\"/></set></think>"
                "<loop/></li></condition><get var=\"x\"/>"));
  const Reply r = b.bot.respond(b.session, "go");
  CHECK(noticed(r, "bytes; cut (limit)"));
  CHECK_FALSE(r.text.empty());
  CHECK(r.text.size() <= Limits{}.reply_bytes);
}

TEST_CASE("limits: nested loops stop at the reply's template steps") {
  const std::string loop_open =
      "<condition var=\"never\"><li value=\"set\">no</li><li><think>x</think>";
  const std::string loop_close = "<loop/></li></condition>";
  TestBot b(cat("GO", "start " + loop_open + loop_open + loop_open + loop_open + loop_close +
                          loop_close + loop_close + loop_close));
  const Reply r = b.bot.respond(b.session, "go");
  CHECK(noticed(r, "template steps; stopped (limit)"));
  CHECK(r.text.rfind("start", 0) == 0);
  CHECK(b.say("go").rfind("start", 0) == 0);  // the next reply starts afresh
}

TEST_CASE("limits: srai that doubles its argument stops within the reply's budget") {
  Options o;
  o.limits.reply_ms = 60000;  // the matching budget, not the clock, is what this test shows
  TestBot b(
      cat("DOUBLE *", "<srai>DOUBLE <star/> <star/></srai>") +
          cat("TWICE *", "<srai>TWICE <star/> <star/></srai><srai>TWICE <star/> <star/></srai>") +
          cat("HI", "hello"),
      {}, o);
  // Before the bounds: each level doubled the text until one match ran out of steps, and the
  // branching form took 20-40 s of 512 srai over 200,000-step matches.
  const Reply r = b.bot.respond(b.session, "double a b c d");
  CHECK(noticed(r, "bytes; cut (limit)"));
  const Reply t = b.bot.respond(b.session, "twice a b c d");
  CHECK(noticed(t, "matching steps; stopped (limit)"));
  CHECK(b.say("hi") == "hello");
}

TEST_CASE("limits: a reply past its wall-clock budget stops with a notice") {
  Options o;
  o.limits.reply_ms = 0;
  o.limits.eval_steps = 100000000;
  o.limits.loop_iterations = 1000000;
  TestBot b(cat("GO", "<condition var=\"n\"><li value=\"x\">no</li><li>a<loop/></li></condition>") +
                cat("HI", "hello"),
            {}, o);
  const Reply r = b.bot.respond(b.session, "go");
  CHECK(noticed(r, "ms; stopped (limit)"));
}

TEST_CASE("limits: templates nested through srai stop at the evaluation depth") {
  std::string open, close;
  for (int i = 0; i < 62; ++i) {
    open += "<sentence>";
    close += "</sentence>";
  }
  TestBot b(cat("X", open + "<srai>X</srai>" + close) + cat("HI", "hello"));
  CHECK(b.report.problems.empty());  // each template is within the load's depth
  const Reply r = b.bot.respond(b.session, "x");
  CHECK(noticed(r, "nested deeper than 512"));
  CHECK(b.say("hi") == "hello");
}

TEST_CASE("limits: successor and predecessor of any integer, no overflow") {
  TestBot b(cat("S *", "<map name=\"successor\"><star/></map>") +
            cat("P *", "<map name=\"predecessor\"><star/></map>") +
            cat("SN", "<map name=\"successor\">-1</map>|<map name=\"predecessor\">-9</map>"));
  CHECK(b.say("s 9223372036854775807") == "9223372036854775808");
  CHECK(b.say("s 99999999999999999999999999") == "100000000000000000000000000");
  CHECK(b.say("s 41") == "42");
  CHECK(b.say("s 007") == "8");
  CHECK(b.say("p 0") == "-1");
  CHECK(b.say("p 100") == "99");
  CHECK(b.say("p 1") == "0");
  CHECK(b.say("sn") == "0|-10");
  CHECK(b.say("s many") == "unknown");
}

TEST_CASE("limits: star indexes past any range read as out of range, not as overflow") {
  TestBot b(cat("X *",
                "[<star index=\"99999999999999999999\"/>][<that index=\"99999999999,1\"/>]"
                "[<input index=\"-3\"/>]"));
  CHECK(b.say("x a") == "[][][x a]");
}

TEST_CASE("limits: a session holds a bounded number of predicates") {
  Options o;
  o.limits.predicates = 3;
  TestBot b(cat("SET * *", "<think><set><name><star/></name><star index=\"2\"/></set></think>ok") +
                cat("GET *", "<get><name><star/></name></get>"),
            {}, o);
  for (const char* name : {"a", "b", "c"})
    b.say(std::string("set ") + name + " 1");
  const Reply r = b.bot.respond(b.session, "set d 1");
  CHECK(noticed(r, "predicates"));
  CHECK(b.say("get d") == "unknown");
  CHECK(b.say("set a 2") == "ok");  // an existing one still changes
  CHECK(b.say("get a") == "2");
}

TEST_CASE("load: a template nested 20,000 deep is a problem at file:line, not a crash") {
  std::string deep;
  for (int i = 0; i < 20000; ++i)
    deep += "<think>";
  deep += "x";
  for (int i = 0; i < 20000; ++i)
    deep += "</think>";
  std::string ok;
  for (int i = 0; i < 40; ++i)
    ok += "<sentence>";
  ok += "fine";
  for (int i = 0; i < 40; ++i)
    ok += "</sentence>";
  TestBot b(cat("OK", ok) + cat("DEEP", deep) + cat("HI", "hello"));
  REQUIRE(b.report.problems.size() == 1);
  CHECK(b.report.problems[0].text().find("test.aiml:4") != std::string::npos);
  CHECK(b.report.problems[0].text().find("deeper than 64") != std::string::npos);
  CHECK(b.say("ok") == "Fine");
  CHECK(b.say("deep") == "");
  CHECK(b.say("hi") == "hello");
}

TEST_CASE("load: a huge or sparse file is refused by its size, before any memory is taken") {
  TestBot b(cat("HI", "hello"));
  fs::resize_file(b.dir / "test.aiml", fs::file_size(b.dir / "test.aiml"));  // stays readable
  { std::ofstream(b.dir / "z.aiml") << ""; }
  fs::resize_file(b.dir / "z.aiml", 64ull << 30);  // sparse: 64 GiB that take no disk
  Bot bot;
  const LoadReport r = bot.load(b.dir.string());
  CHECK(problem(r, "z.aiml", "over the limit"));
  Session s;
  CHECK(bot.respond(s, "hi").text == "hello");
  // One file named directly: the same cap.
  Bot single;
  CHECK(problem(single.load((b.dir / "z.aiml").string()), "z.aiml", "over the limit"));
}

TEST_CASE("load: files that are not regular, or lead outside the bot's folder, are refused") {
  TestBot b(cat("HI", "hello") + cat("WHO", "<map name=\"passwd\">root</map>") +
            cat("COLOUR", "<map name=\"colours\">sky</map>"));
  fs::create_directories(b.dir / "maps");
  fs::create_symlink("/etc/passwd", b.dir / "maps" / "passwd.txt");
  std::ofstream(b.dir / "real.txt") << "sky:blue\n";
  fs::create_symlink(b.dir / "real.txt", b.dir / "maps" / "colours.txt");  // inside: allowed
  REQUIRE(::mkfifo((b.dir / "fifo.aiml").c_str(), 0600) == 0);
  Bot bot;
  const LoadReport r = bot.load(b.dir.string());
  CHECK(problem(r, "passwd.txt", "outside the bot's folder"));
  CHECK(problem(r, "fifo.aiml", "not a regular file"));
  Session s;
  CHECK(bot.respond(s, "who").text == "unknown");  // /etc/passwd was never read
  CHECK(bot.respond(s, "colour").text == "blue");
  CHECK(bot.respond(s, "hi").text == "hello");
}
