// libFuzzer target for the conversation-set reader (tests/dialog/first_conversations.txt's
// format) and the acceptability check: never crash; an error names a line and a column; what is
// read stays within its caps.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "toon/dialog/conversation_set.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace toon::dialog;
  if (size > (1u << 16)) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto set = parseConversationSet(text, "fuzz.txt");
  if (!set) {
    if (set.error().line < 1 || set.error().column < 1 || set.error().message.empty()) std::abort();
    return 0;
  }
  if (set.value().lineCount() > kConversationLines) std::abort();
  for (const ConversationSession& s : set.value().sessions) {
    for (const ConversationLine& l : s.lines) {
      if (l.input.empty() || l.input.size() > kConversationInputBytes) std::abort();
      (void)unacceptable(set.value(), l, "I am sorry about my cat, my my my.");
      (void)unacceptable(set.value(), l, l.input);
    }
  }
  return 0;
}
