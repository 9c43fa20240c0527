// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/talk/responders.h"

#include "toon/dialog/chat_stream.h"
#include "toon/dialog/llm_responder.h"

namespace toon::talk {

base::Result<std::shared_ptr<dialog::SharedBot>> loadBot(const std::string& path,
                                                         const dialog::Options& options,
                                                         std::vector<std::string>& notices) {
  auto shared = std::make_shared<dialog::SharedBot>();
  shared->bot = dialog::Bot(options);
  const dialog::LoadReport report = shared->bot.load(path);
  for (const dialog::LoadProblem& p : report.problems)
    notices.push_back(p.text());
  if (shared->bot.categoryCount() == 0)
    return base::Error{path, 0, 0, "no AIML categories loaded: nothing to chat with"};
  return shared;
}

dialog::Reply FixedReply::answer(std::string_view, const dialog::SentenceSink& on_sentence) {
  dialog::Reply r;
  r.text = text_;
  r.mood = mood_;
  if (on_sentence) {
    for (const std::string& s : dialog::sentences(r.text))
      on_sentence(s, r.mood);
  }
  return r;
}

base::Result<std::unique_ptr<dialog::Responder>> makeResponder(
    const ResponderOptions& options, std::shared_ptr<dialog::SharedBot> bot) {
  std::unique_ptr<dialog::Responder> responder =
      std::make_unique<dialog::AimlResponder>(std::move(bot));
  if (options.url.empty()) return responder;
  dialog::LlmOptions llm;
  llm.url = options.url;
  if (!options.model.empty()) llm.model = options.model;
  auto r = dialog::LlmResponder::create(std::move(llm), std::move(responder));
  if (!r) return r.error();
  return std::unique_ptr<dialog::Responder>(std::move(r.value()));
}

}  // namespace toon::talk
