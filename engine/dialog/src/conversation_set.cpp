// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/dialog/conversation_set.h"

#include <algorithm>
#include <cctype>

#include "text.h"
#include "toon/base/text_reader.h"

namespace toon::dialog {
namespace {

base::Error errorAt(std::string_view file, int line, int column, std::string message) {
  return base::Error{std::string(file), line, column, std::move(message)};
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && text::isBlank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && text::isBlank(s.back()))
    s.remove_suffix(1);
  return s;
}

// The regex of a line, or the error at its column.
std::optional<base::Error> compiled(std::string_view re, std::string_view file, int line,
                                    int column, std::regex& out) {
  if (re.empty()) return errorAt(file, line, column, "an empty regular expression");
  if (re.size() > kConversationRegexBytes)
    return errorAt(file, line, column,
                   "a regular expression longer than " + std::to_string(kConversationRegexBytes) +
                       " bytes (limit)");
  try {
    out = std::regex(std::string(re), std::regex::ECMAScript | std::regex::icase);
  } catch (const std::regex_error& e) {
    return errorAt(file, line, column, std::string("not a regular expression: ") + e.what());
  }
  return std::nullopt;
}

// Lower-case words of letters, digits and apostrophes ("i'm" stays one word).
std::vector<std::string> plainWords(std::string_view s) {
  std::string out;
  for (char ch : text::lower(s)) {
    const auto c = static_cast<unsigned char>(ch);
    out += (c >= 0x80 || std::isalnum(c) || ch == '\'') ? ch : ' ';
  }
  return text::words(out);
}

// The user's own words that an echo must turn ("my" → "your"); "I" and "me" are left out, since
// the bot's own "I like cats too" and "tell me more" are no echoes.
bool firstPerson(const std::string& w) {
  return w == "my" || w == "mine" || w == "myself";
}

}  // namespace

size_t ConversationSet::lineCount() const {
  size_t n = 0;
  for (const ConversationSession& s : sessions)
    n += s.lines.size();
  return n;
}

base::Result<ConversationSet> parseConversationSet(std::string_view text, std::string_view file) {
  ConversationSet set;
  set.file = std::string(file);
  base::text::LineSource lines(text, file);
  size_t count = 0;
  while (std::optional<std::string_view> raw = lines.next()) {
    const int n = lines.lineNumber();
    const std::string_view line = trimmed(*raw);
    if (line.empty() || line[0] == '#') continue;
    const int column = static_cast<int>(line.data() - raw->data()) + 1;
    if (line.rfind("---", 0) == 0) {
      set.sessions.push_back({n, std::string(trimmed(line.substr(3))), {}});
      continue;
    }
    if (set.sessions.empty()) {
      if (line == "held-out") {
        set.held_out = true;
        continue;
      }
      if (line.rfind("default:", 0) == 0) {
        const std::string_view re = trimmed(line.substr(8));
        std::regex r;
        if (auto e = compiled(re, file, n, column + static_cast<int>(re.data() - line.data()), r))
          return *e;
        set.defaults.push_back(std::move(r));
        continue;
      }
      return errorAt(file, n, column, "a line before the first session (\"--- TITLE\")");
    }
    if (++count > kConversationLines)
      return errorAt(file, n, column,
                     "more than " + std::to_string(kConversationLines) + " lines (limit)");
    ConversationLine l;
    l.line = n;
    const size_t arrow = line.rfind("=> ", 0) == 0 ? 0 : line.find(" => ");
    l.input = std::string(trimmed(line.substr(0, arrow)));
    if (l.input.empty()) return errorAt(file, n, column, "an empty line typed before \"=>\"");
    if (l.input.size() > kConversationInputBytes)
      return errorAt(
          file, n, column,
          "a line typed longer than " + std::to_string(kConversationInputBytes) + " bytes (limit)");
    if (arrow != std::string_view::npos) {
      const size_t after = arrow == 0 ? 3 : arrow + 4;
      const std::string_view re = trimmed(line.substr(after));
      const int re_column = column + static_cast<int>(after);
      if (auto e = compiled(re, file, n, re_column, l.expect_re)) return *e;
      l.expect = std::string(re);
    }
    set.sessions.back().lines.push_back(std::move(l));
  }
  if (lines.error()) return *lines.error();
  return set;
}

std::string unacceptable(const ConversationSet& set, const ConversationLine& line,
                         std::string_view reply) {
  const std::string r = text::collapse(reply);
  if (r.empty()) return "empty";
  for (const std::regex& d : set.defaults) {
    if (std::regex_search(r, d)) return "a default reply";
  }
  if (!line.expect.empty() && !std::regex_search(r, line.expect_re))
    return "does not contain /" + line.expect + "/";
  const std::vector<std::string> in = plainWords(line.input);
  const std::vector<std::string> out = plainWords(r);
  for (size_t i = 0; i + 3 <= in.size(); ++i) {
    if (!firstPerson(in[i]) && !firstPerson(in[i + 1]) && !firstPerson(in[i + 2])) continue;
    for (size_t k = 0; k + 3 <= out.size(); ++k) {
      if (std::equal(in.begin() + static_cast<ptrdiff_t>(i),
                     in.begin() + static_cast<ptrdiff_t>(i + 3),
                     out.begin() + static_cast<ptrdiff_t>(k)))
        return "echoes \"" + in[i] + " " + in[i + 1] + " " + in[i + 2] + "\" unchanged";
    }
  }
  return "";
}

ConversationScore scoreConversations(Bot& bot, const ConversationSet& set) {
  ConversationScore score;
  for (const ConversationSession& s : set.sessions) {
    Session session;
    for (const ConversationLine& l : s.lines) {
      const Reply reply = bot.respond(session, l.input);
      std::string why = unacceptable(set, l, reply.text);
      ++score.lines;
      score.acceptable += why.empty() ? 1 : 0;
      score.exchanges.push_back({&s, &l, reply.text, std::move(why)});
    }
  }
  return score;
}

}  // namespace toon::dialog
