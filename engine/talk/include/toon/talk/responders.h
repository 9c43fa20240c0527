// Who answers in a turn: one loaded AIML bot shared by every conversation of a process (each with
// its own session), optionally behind a language model's chat-completions endpoint; and a fixed
// text for `say`. The bot is loaded here, the one place that says a bot is empty.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "toon/base/result.h"
#include "toon/dialog/bot.h"
#include "toon/dialog/responder.h"

namespace toon::talk {

// Loads the bot folder (or .aiml file) at `path`. A bot with errors still loads with what it could
// (each problem's text goes to `notices`); one with no categories at all fails, naming the path.
base::Result<std::shared_ptr<dialog::SharedBot>> loadBot(const std::string& path,
                                                         const dialog::Options& options,
                                                         std::vector<std::string>& notices);

// Answers every line with the same text and mood (what `say` speaks).
class FixedReply final : public dialog::Responder {
 public:
  FixedReply(std::string text, std::optional<dialog::Mood> mood, std::string name = "say")
      : text_(std::move(text)), mood_(std::move(mood)), name_(std::move(name)) {}
  std::string name() const override { return name_; }

 protected:
  dialog::Reply answer(std::string_view line, const dialog::SentenceSink& on_sentence) override;

 private:
  std::string text_;
  std::optional<dialog::Mood> mood_;
  std::string name_;
};

// What answers beside the bot: a chat-completions endpoint, or none.
struct ResponderOptions {
  // An OpenAI-compatible chat-completions endpoint (http://host:port[/path]) that answers,
  // streamed, with the bot as its fallback; empty: the bot alone.
  std::string url;
  std::string model;  // the endpoint's "model"; empty: the responder's default
};

// One conversation's responder: the bot, behind the endpoint when `options` names one. Fails on
// an endpoint URL that cannot be used (it is not contacted here).
base::Result<std::unique_ptr<dialog::Responder>> makeResponder(
    const ResponderOptions& options, std::shared_ptr<dialog::SharedBot> bot);

}  // namespace toon::talk
