// Who answers the user: the chat asks a Responder for a reply and its mood, and does not care
// whether an AIML bot (AimlResponder) or a language model behind an HTTP endpoint (LlmResponder,
// llm_responder.h) gives them.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "toon/dialog/bot.h"

namespace toon::dialog {

// Called with each sentence of a reply as soon as it is complete, in order, with the reply's mood
// (known before the first sentence; nullopt: none).
using SentenceSink =
    std::function<void(std::string_view sentence, const std::optional<Mood>& mood)>;

class Responder {
 public:
  virtual ~Responder() = default;
  // Answers one line of the user's (UTF-8): the text to say, the mood it carries, notices. With
  // `on_sentence`, each sentence is handed on as soon as it is there, before reply() returns (a
  // streamed reply's first sentence long before its last); the sentences make up the text.
  Reply reply(std::string_view line, const SentenceSink& on_sentence = {}) {
    return answer(line, on_sentence);
  }
  // The name it goes by ("Toony").
  virtual std::string name() const = 0;

 protected:
  virtual Reply answer(std::string_view line, const SentenceSink& on_sentence) = 0;
};

// A bot that several conversations answer from (serve's sessions): one graph, a lock around it
// (answering changes it: learning, its random choices), each conversation's predicates in its own
// Session.
struct SharedBot {
  Bot bot;
  std::mutex mutex;
};

// A loaded AIML bot answering one user's session; its sentences are handed on once the reply is
// made. What the session <learn>s goes when the responder does (Bot::forgetSession).
class AimlResponder final : public Responder {
 public:
  explicit AimlResponder(std::shared_ptr<SharedBot> bot) : bot_(std::move(bot)) {}
  // A bot of its own.
  explicit AimlResponder(Bot bot);
  ~AimlResponder() override;
  AimlResponder(const AimlResponder&) = delete;
  AimlResponder& operator=(const AimlResponder&) = delete;
  // The bot's "name" property, else "bot".
  std::string name() const override;

 protected:
  Reply answer(std::string_view line, const SentenceSink& on_sentence) override;

 private:
  std::shared_ptr<SharedBot> bot_;
  Session session_;
};

}  // namespace toon::dialog
