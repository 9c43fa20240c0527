// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/dialog/chat_stream.h"
#include "toon/dialog/responder.h"

namespace toon::dialog {

AimlResponder::AimlResponder(Bot bot) : bot_(std::make_shared<SharedBot>()) {
  bot_->bot = std::move(bot);
}

AimlResponder::~AimlResponder() {
  const std::lock_guard<std::mutex> lock(bot_->mutex);
  bot_->bot.forgetSession(session_);
}

Reply AimlResponder::answer(std::string_view line, const SentenceSink& on_sentence) {
  Reply r;
  {
    const std::lock_guard<std::mutex> lock(bot_->mutex);
    r = bot_->bot.respond(session_, line);
  }
  if (on_sentence) {
    for (const std::string& s : sentences(r.text))
      on_sentence(s, r.mood);
  }
  return r;
}

std::string AimlResponder::name() const {
  return bot_->bot.property("name").value_or("bot");
}

}  // namespace toon::dialog
