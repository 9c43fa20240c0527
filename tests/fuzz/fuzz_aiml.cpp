// libFuzzer target for the AIML reader and interpreter: never crash or hang on any file, and
// answer a few inputs with whatever loaded, within the limits.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "toon/dialog/bot.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 18)) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  toon::dialog::Options options;
  options.seed = 1;
  options.now = 0;
  toon::dialog::Bot bot(options);
  const toon::dialog::LoadReport report = bot.loadText(text, "fuzz.aiml");
  for (const auto& p : report.problems) {
    if (p.message.empty()) std::abort();
  }
  for (const auto& p : bot.check()) {  // srai cycles, unreachable patterns, bare echoes
    if (!p.warning || p.message.empty()) std::abort();
  }
  toon::dialog::Session session;
  for (std::string_view input :
       {"hello", "what is your name", "my name is fuzz", "a b c d e f g", ""}) {
    const toon::dialog::Reply reply = bot.respond(session, input);
    if (reply.text.size() > options.limits.reply_bytes) std::abort();
  }
  return 0;
}
