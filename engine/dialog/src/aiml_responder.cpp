// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/dialog/responder.h"

namespace toon::dialog {

AimlResponder::AimlResponder(Bot bot) : bot_(std::move(bot)) {}

Reply AimlResponder::reply(std::string_view line) {
  return bot_.respond(session_, line);
}

std::string AimlResponder::name() const {
  return bot_.property("name").value_or("bot");
}

}  // namespace toon::dialog
