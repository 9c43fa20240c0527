// The chat's Responder interface, with the AIML bot behind it.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <memory>

#include "toon/dialog/responder.h"

using namespace toon;

TEST_CASE("responder: the AIML bot answers through the interface, with its mood and session") {
  dialog::Bot bot;
  const dialog::LoadReport r = bot.loadText(
      "<aiml><category><pattern>MY NAME IS *</pattern><template><think><set "
      "name=\"who\"><star/></set></think>Hello <get name=\"who\"/>.<oob><emotion "
      "intensity=\"0.6\">joy</emotion></oob></template></category>"
      "<category><pattern>WHO AM I</pattern><template>You are <get name=\"who\"/>.</template>"
      "</category></aiml>",
      "mem.aiml");
  REQUIRE(r.problems.empty());
  std::unique_ptr<dialog::Responder> responder =
      std::make_unique<dialog::AimlResponder>(std::move(bot));
  CHECK(responder->name() == "bot");  // no name property: the fallback
  const dialog::Reply hello = responder->reply("my name is Kim");
  CHECK(hello.text == "Hello Kim.");
  REQUIRE(hello.mood.has_value());
  CHECK(hello.mood->emotion == "joy");
  CHECK(responder->reply("who am I").text == "You are Kim.");  // the session is kept
}
