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

bool problem(const LoadReport& r, const std::string& file, const std::string& what) {
  return std::any_of(r.problems.begin(), r.problems.end(), [&](const LoadProblem& p) {
    return p.text().find(file) != std::string::npos && p.text().find(what) != std::string::npos;
  });
}

}  // namespace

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
