// <learn> and <learnf>: what is learned, what is kept on disk, and how much one session may teach.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_bot.h"
#include "toon/dialog/bot.h"

using namespace toon::dialog;
using namespace toon::dialog::testing;
namespace fs = std::filesystem;

namespace {

// A fresh, empty folder for learnf.aiml, removed at the end.
struct Folder {
  fs::path path;
  explicit Folder(const std::string& name)
      : path(fs::temp_directory_path() / ("toonface-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
};

const std::string kTeach = cat(
    "TEACH *",
    "<learnf><category><pattern>SHOW</pattern><template>Tom &amp; Jerry &lt;3</template></category>"
    "<category><pattern>I LIKE *</pattern><template>You like <star/>, says <eval><star/></eval>."
    "</template></category>"
    "<category><pattern>PURR</pattern><topic>CATS</topic><template>purr purr</template></category>"
    "<category><pattern>YES</pattern><that>KNOCK KNOCK</that><template>who is there"
    "</template></category></learnf>ok");
const std::string kBot = kTeach + cat("CATS", "<think><set name=\"topic\">cats</set></think>meow") +
                         cat("KNOCK", "Knock knock.") + cat("*", "default");

std::vector<std::string> answers(Bot& bot) {
  Session s;
  std::vector<std::string> out;
  for (const char* in : {"show", "i like cheese", "purr", "cats", "purr", "knock", "yes", "yes"})
    out.push_back(bot.respond(s, in).text);
  return out;
}

}  // namespace

TEST_CASE(
    "learnf: what it writes reloads to the same answers (escaped, unevaluated, topic, that)") {
  Folder folder("learnf-roundtrip");
  Options o;
  o.learnf_folder = folder.path.string();
  TestBot b(kBot, {}, o);
  CHECK(b.say("teach ann") == "ok");
  const std::vector<std::string> learned = answers(b.bot);
  CHECK(learned == std::vector<std::string>{"Tom & Jerry <3", "You like cheese, says ann.",
                                            "default", "meow", "purr purr", "Knock knock.",
                                            "who is there", "default"});
  // The file is AIML: the template's <star/> kept, <eval> done, & escaped.
  std::ifstream in(folder.path / "learnf.aiml");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(xml.find("Tom &amp; Jerry &lt;3") != std::string::npos);
  CHECK(xml.find("You like <star/>, says ann.") != std::string::npos);
  CHECK(xml.find("<topic>CATS</topic>") != std::string::npos);
  CHECK(xml.find("<that>KNOCK KNOCK</that>") != std::string::npos);
  // A restarted bot (same folder, same options) loads it after its own files.
  Bot reloaded(o);
  const LoadReport r = reloaded.load(b.dir.string());
  CHECK(r.problems.empty());
  CHECK(answers(reloaded) == learned);
  // And learning more adds to the file instead of starting it again.
  Session s;
  reloaded.loadText(
      "<aiml>" +
          cat("MORE",
              "<learnf><category><pattern>PING</pattern><template>pong</template></category>"
              "</learnf>ok") +
          "</aiml>",
      "more.aiml");
  CHECK(reloaded.respond(s, "more").text == "ok");
  Bot third(o);
  third.load(b.dir.string());
  CHECK(answers(third) == learned);
  Session s3;
  CHECK(third.respond(s3, "ping").text == "pong");
}

TEST_CASE("learnf: the file stops growing at its cap, with a notice") {
  Folder folder("learnf-cap");
  Options o;
  o.learnf_folder = folder.path.string();
  o.limits.learnf_bytes = 300;
  TestBot b(cat("TEACH *",
                "<learnf><category><pattern>Q <eval><star/></eval></pattern><template>"
                "answer <eval><star/></eval></template></category></learnf>ok"),
            {}, o);
  Reply last;
  for (int i = 0; i < 10; ++i)
    last = b.bot.respond(b.session, "teach w" + std::to_string(i));
  CHECK(std::any_of(last.notices.begin(), last.notices.end(), [](const std::string& n) {
    return n.find("not written") != std::string::npos;
  }));
  CHECK(fs::file_size(folder.path / "learnf.aiml") < 400);
  CHECK(b.say("q w9") == "answer w9");  // still learned, in memory
}

TEST_CASE("learn: a session's learned categories are capped, the oldest forgotten") {
  Options o;
  o.limits.learned_per_session = 3;
  TestBot b(cat("TEACH * *",
                "<learn><category><pattern><eval><star/></eval></pattern><template><eval>"
                "<star index=\"2\"/></eval></template></category></learn>ok") +
                cat("W1", "original") + cat("*", "default"),
            {}, o);
  const size_t before = b.bot.categoryCount();
  CHECK(b.say("teach w1 learned") == "ok");
  CHECK(b.say("w1") == "learned");
  for (const char* w : {"w2", "w3"})
    b.say(std::string("teach ") + w + " x");
  const Reply r = b.bot.respond(b.session, "teach w4 x");
  CHECK(std::any_of(r.notices.begin(), r.notices.end(),
                    [](const std::string& n) { return n.find("oldest") != std::string::npos; }));
  CHECK(b.say("w1") == "original");  // forgotten: what it replaced is back
  CHECK(b.say("w4") == "x");
  CHECK(b.bot.categoryCount() == before + 3);
  // Teaching on and on reuses the forgotten slots: the bot stays the same size.
  for (int i = 0; i < 2000; ++i)
    b.say("teach k" + std::to_string(i % 50) + " v");
  CHECK(b.bot.categoryCount() == before + 3);
  CHECK(b.say("k49") == "v");
  CHECK(b.say("k0") == "default");
  // Another session's teaching counts for itself, and is its own.
  Session other;
  b.bot.respond(other, "teach z1 zed");
  CHECK(b.bot.respond(other, "z1").text == "zed");
  CHECK(b.say("z1") == "default");
  CHECK(b.say("k49") == "v");
}

TEST_CASE("learn: what one session teaches, another does not hear, and it goes with its session") {
  // Rosie-style: a line teaches a category; a stranger asking the question must not be told.
  const std::string teach = cat("* LIKES TO *",
                                "<think><learn><category><pattern>WHAT DOES <eval><star/></eval> "
                                "LIKE</pattern><template><eval><star/></eval> likes to "
                                "<eval><star index=\"2\"/></eval>.</template></category></learn>"
                                "</think>I will remember that.") +
                            cat("*", "I do not know.");
  TestBot t(teach);
  Bot& bot = t.bot;
  Session a, b;
  CHECK(bot.respond(a, "Jessica likes to visit my secret lab at 42 Elm Street").text ==
        "I will remember that.");
  CHECK(bot.respond(b, "what does Jessica like").text == "I do not know.");
  CHECK(bot.respond(a, "what does Jessica like").text ==
        "Jessica likes to visit my secret lab at 42 Elm Street.");
  // b teaches the same pattern its own way: each hears its own
  bot.respond(b, "Jessica likes to swim");
  CHECK(bot.respond(b, "what does Jessica like").text == "Jessica likes to swim.");
  CHECK(bot.respond(a, "what does Jessica like").text ==
        "Jessica likes to visit my secret lab at 42 Elm Street.");
  // a's conversation ends: what it taught is gone, b's stays
  bot.forgetSession(a);
  CHECK(a.learned.empty());
  Session c;
  CHECK(bot.respond(c, "what does Jessica like").text == "I do not know.");
  CHECK(bot.respond(b, "what does Jessica like").text == "Jessica likes to swim.");
  bot.forgetSession(b);
  CHECK(bot.respond(b, "what does Jessica like").text == "I do not know.");
}
