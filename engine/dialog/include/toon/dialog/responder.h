// Who answers the user: the chat asks a Responder for a reply and its mood, and does not care
// whether an AIML bot (AimlResponder, the first kind) or something else gives them.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "toon/dialog/bot.h"

namespace toon::dialog {

class Responder {
 public:
  virtual ~Responder() = default;
  // Answers one line of the user's (UTF-8): the text to say, the mood it carries, notices.
  virtual Reply reply(std::string_view line) = 0;
  // The name it goes by ("Toony").
  virtual std::string name() const = 0;
};

// A loaded AIML bot with one user's session.
class AimlResponder final : public Responder {
 public:
  explicit AimlResponder(Bot bot);
  Reply reply(std::string_view line) override;
  // The bot's "name" property, else "bot".
  std::string name() const override;

 private:
  Bot bot_;
  Session session_;
};

}  // namespace toon::dialog
