// A conversation set: sessions of lines as people type them, each with what a sensible reply
// contains, and the check that says whether a bot's reply to each is acceptable (issue 29). Read
// by the conversation test and by `toonface bench dialog`; the format is in
// tests/dialog/first_conversations.txt.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <regex>
#include <string>
#include <string_view>
#include <vector>

#include "toon/base/result.h"
#include "toon/dialog/bot.h"

namespace toon::dialog {

// Caps on a conversation set's text; past any of them it is refused with file:line:column.
inline constexpr size_t kConversationLines = 100000;     // lines typed, all sessions together
inline constexpr size_t kConversationRegexBytes = 1000;  // one "=> REGEX" or "default: REGEX"
inline constexpr size_t kConversationInputBytes = 2000;  // one line typed (the bot's input cap)

struct ConversationLine {
  int line = 0;        // 1-based line in the file
  std::string input;   // what the user types
  std::string expect;  // what the reply must contain (ECMAScript, case aside); "" when nothing
  std::regex expect_re;
};

struct ConversationSession {
  int line = 0;  // of its "--- TITLE"
  std::string title;
  std::vector<ConversationLine> lines;
};

struct ConversationSet {
  std::string file;
  bool held_out = false;             // "held-out": lines the bot was not written from
  std::vector<std::regex> defaults;  // what the bot's default replies look like
  std::vector<ConversationSession> sessions;
  size_t lineCount() const;
};

// Reads a conversation set; `file` names it in errors. Fails on a line typed before the first
// session, an empty input or regex, a regex that does not compile, and past the caps above.
base::Result<ConversationSet> parseConversationSet(std::string_view text, std::string_view file);

// Why a reply is not acceptable, or "" when it is: empty, a default, without what it must
// contain, or echoing the user's first-person words unchanged (three words in a row of the input,
// one of them my, mine or myself, that the reply repeats).
std::string unacceptable(const ConversationSet& set, const ConversationLine& line,
                         std::string_view reply);

struct ConversationExchange {
  const ConversationSession* session = nullptr;
  const ConversationLine* line = nullptr;
  std::string reply;
  std::string why;  // "" when acceptable
};

struct ConversationScore {
  size_t lines = 0;
  size_t acceptable = 0;
  std::vector<ConversationExchange> exchanges;  // every line, in order
  double share() const {
    return lines == 0 ? 0.0 : static_cast<double>(acceptable) / static_cast<double>(lines);
  }
};

// Plays every session of `set` through `bot`, each in a fresh Session, and judges each reply.
ConversationScore scoreConversations(Bot& bot, const ConversationSet& set);

}  // namespace toon::dialog
