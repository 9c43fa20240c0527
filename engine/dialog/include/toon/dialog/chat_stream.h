// Reading a chat-completions reply as it streams in: server-sent event lines, the text each event
// adds, and the reply put together from them — a mood tag taken off its start, sentences handed on
// as soon as they are complete, the size bounded. No network here (see llm_responder.h).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "toon/base/result.h"
#include "toon/dialog/bot.h"

namespace toon::dialog {

// Splits a server-sent event stream into the payloads of its "data:" lines. Bytes are fed as they
// arrive, in pieces of any size; other fields (event:, id:, comments) are skipped.
class SseLines {
 public:
  // `max_line`: a longer line is an error (the stream is not one this reader can follow).
  explicit SseLines(size_t max_line = 65536) : max_line_(max_line) {}
  // Calls `on_data` with each complete data line's payload (leading space removed). Returns false
  // when a line is too long or `on_data` returns false (stop reading).
  bool feed(std::string_view bytes, const std::function<bool(std::string_view data)>& on_data);

 private:
  std::string pending_;
  size_t max_line_;
};

// What one chat-completions event (or a whole non-streamed answer) carries.
struct ChatDelta {
  std::string text;   // choices[0].delta.content, else choices[0].message.content; "" when none
  std::string error;  // error.message (or error as a string) when the server reports one
};

// Reads one event's JSON. Fails on JSON that is malformed, nested deeper than 32 or over 1 MB,
// with the column (1-based byte) where reading stopped.
base::Result<ChatDelta> chatDelta(std::string_view json);

// The emotion a mood tag's word names (joy, sadness, anger, fear, disgust, surprise, neutral; a
// few everyday synonyms such as "happy" or "sad"), or nullopt.
std::optional<std::string> moodWord(std::string_view word);

// What of a language model's streamed text may be spoken and shown: invalid UTF-8 replaced by
// U+FFFD (a character cut between two pieces is waited for), a reasoning model's <think>…</think>
// (or <thinking>) dropped (unclosed: to the end), HTML and SSML tags dropped, Markdown's emphasis
// and code marks (* ` ~~ __), heading and quote marks and list bullets at a line's start dropped,
// a link [text](url) kept as its text, C1 control characters dropped. Fed in pieces of any size.
class SpokenText {
 public:
  // The clean text of `piece` that is certain so far (some may be held back until it is known).
  std::string add(std::string_view piece);
  // The stream ended: what was held back, as it is clean.
  std::string finish();

 private:
  void put(char c, std::string& out);
  void flushHold(std::string& out);
  std::string utf8_;        // the start of a character cut at the end of the last piece
  std::string hold_;        // a tag, link or mark whose end is not here yet
  std::string think_tail_;  // the last bytes inside <think>, lower case, to find its end
  bool in_think_ = false;
  bool line_start_ = true;
  bool link_text_ = false;   // between "](" and ")": a link's address, dropped
  bool skip_blank_ = false;  // after a heading's, quote's or bullet's mark
  char last_ = ' ';          // the last character handed out, in an earlier piece
};

// A reply put together from streamed text: an optional mood tag ("[mood:joy]", "[mood: sad 0.6]")
// at its very start is taken off and read; each sentence goes to the sink as soon as it ends
// (. ! ? or … before a space, or a line break); no more than `max_bytes` of text are kept.
class ReplyAssembler {
 public:
  using Sink = std::function<void(std::string_view sentence, const std::optional<Mood>& mood)>;
  ReplyAssembler(size_t max_bytes, Sink sink) : max_bytes_(max_bytes), sink_(std::move(sink)) {}

  // Adds streamed text (through SpokenText). Returns false once the size bound is reached (what
  // fits is kept).
  bool add(std::string_view text);
  // The stream ended: hands on the last sentence (and the mood, if no sentence did yet).
  void finish();

  // The mood read from the tag: nullopt while undecided, then the tag's or "neutral".
  const std::optional<Mood>& mood() const { return mood_; }
  // The sentences handed on so far, joined by spaces.
  const std::string& text() const { return text_; }
  bool cut() const { return cut_; }

 private:
  void decideMood(bool at_end);
  void emit(std::string sentence);
  void addClean(std::string_view piece);
  SpokenText spoken_;
  size_t max_bytes_;
  Sink sink_;
  std::string head_;     // text before the mood is decided
  std::string current_;  // the sentence being built
  std::string text_;
  std::optional<Mood> mood_;
  size_t kept_ = 0;  // bytes of text accepted
  bool cut_ = false;
};

// Splits finished text into sentences as ReplyAssembler does (for replies that come whole).
std::vector<std::string> sentences(std::string_view text);

}  // namespace toon::dialog
