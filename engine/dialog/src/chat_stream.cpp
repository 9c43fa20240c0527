// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/dialog/chat_stream.h"

#include <array>
#include <cctype>
#include <cstdlib>

#include "toon/base/utf8.h"

namespace toon::dialog {
namespace {

constexpr int kMaxJsonDepth = 32;
constexpr size_t kMaxJsonBytes = 1u << 20;
constexpr size_t kMaxMoodTag = 48;  // "[mood: surprise 0.75]" and room to spare

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

char lower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

// A JSON reader that keeps only the strings at the paths a chat-completions event uses.
struct JsonReader {
  std::string_view s;
  size_t i = 0;
  const char* failure = nullptr;
  std::vector<std::string> path;  // keys, and "#N" for array indices
  ChatDelta out;
  bool have_delta = false;

  bool fail(const char* message) {
    if (!failure) failure = message;
    return false;
  }
  void skipSpace() {
    while (i < s.size() && isSpace(s[i]))
      ++i;
  }
  bool at(std::initializer_list<const char*> want) const {
    if (path.size() != want.size()) return false;
    size_t k = 0;
    for (const char* w : want)
      if (path[k++] != w) return false;
    return true;
  }
  bool hex4(uint32_t& v) {
    if (i + 4 > s.size()) return fail("a \\u escape needs four hex digits");
    v = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = s[i++];
      v <<= 4;
      if (c >= '0' && c <= '9') {
        v |= static_cast<uint32_t>(c - '0');
      } else if (lower(c) >= 'a' && lower(c) <= 'f') {
        v |= static_cast<uint32_t>(lower(c) - 'a' + 10);
      } else {
        return fail("a \\u escape needs four hex digits");
      }
    }
    return true;
  }
  bool string(std::string& text) {
    ++i;  // the opening quote
    while (true) {
      if (i >= s.size()) return fail("a string is not closed");
      const char c = s[i];
      if (c == '"') {
        ++i;
        return true;
      }
      if (static_cast<unsigned char>(c) < 0x20) return fail("a control character in a string");
      if (c != '\\') {
        text += c;
        ++i;
        continue;
      }
      if (++i >= s.size()) return fail("a string is not closed");
      const char e = s[i++];
      switch (e) {
        case '"':
          text += '"';
          break;
        case '\\':
          text += '\\';
          break;
        case '/':
          text += '/';
          break;
        case 'b':
          text += '\b';
          break;
        case 'f':
          text += '\f';
          break;
        case 'n':
          text += '\n';
          break;
        case 'r':
          text += '\r';
          break;
        case 't':
          text += '\t';
          break;
        case 'u': {
          uint32_t cp = 0;
          if (!hex4(cp)) return false;
          if (cp >= 0xD800 && cp <= 0xDBFF && i + 1 < s.size() && s[i] == '\\' && s[i + 1] == 'u') {
            const size_t back = i;
            i += 2;
            uint32_t low = 0;
            if (!hex4(low)) return false;
            if (low >= 0xDC00 && low <= 0xDFFF) {
              cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
            } else {
              i = back;  // not a pair: the high half alone is replaced below
            }
          }
          if (cp >= 0xD800 && cp <= 0xDFFF) cp = 0xFFFD;
          base::utf8::append(cp, text);
          break;
        }
        default:
          return fail("an unknown escape in a string");
      }
    }
  }
  bool literal(std::string_view word) {
    if (s.substr(i, word.size()) != word) return fail("an unknown word (true, false or null?)");
    i += word.size();
    return true;
  }
  bool number() {
    const size_t start = i;
    if (i < s.size() && s[i] == '-') ++i;
    size_t digits = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9')
      ++i, ++digits;
    if (digits == 0) return fail("a number needs digits");
    if (i < s.size() && s[i] == '.') {
      ++i;
      digits = 0;
      while (i < s.size() && s[i] >= '0' && s[i] <= '9')
        ++i, ++digits;
      if (digits == 0) return fail("a number needs digits after its point");
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
      ++i;
      if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
      digits = 0;
      while (i < s.size() && s[i] >= '0' && s[i] <= '9')
        ++i, ++digits;
      if (digits == 0) return fail("a number needs digits in its exponent");
    }
    return i > start;
  }
  bool value(int depth) {
    if (depth > kMaxJsonDepth) return fail("nested too deep");
    skipSpace();
    if (i >= s.size()) return fail("a value is missing");
    const char c = s[i];
    if (c == '{') {
      ++i;
      skipSpace();
      if (i < s.size() && s[i] == '}') return ++i, true;
      while (true) {
        skipSpace();
        if (i >= s.size() || s[i] != '"') return fail("an object key must be a string");
        std::string key;
        if (!string(key)) return false;
        skipSpace();
        if (i >= s.size() || s[i] != ':') return fail("a ':' is missing after a key");
        ++i;
        path.push_back(std::move(key));
        if (!value(depth + 1)) return false;
        path.pop_back();
        skipSpace();
        if (i < s.size() && s[i] == ',') {
          ++i;
          continue;
        }
        if (i < s.size() && s[i] == '}') return ++i, true;
        return fail("a ',' or '}' is missing in an object");
      }
    }
    if (c == '[') {
      ++i;
      skipSpace();
      if (i < s.size() && s[i] == ']') return ++i, true;
      for (size_t index = 0;; ++index) {
        path.push_back("#" + std::to_string(index));
        if (!value(depth + 1)) return false;
        path.pop_back();
        skipSpace();
        if (i < s.size() && s[i] == ',') {
          ++i;
          continue;
        }
        if (i < s.size() && s[i] == ']') return ++i, true;
        return fail("a ',' or ']' is missing in an array");
      }
    }
    if (c == '"') {
      std::string text;
      if (!string(text)) return false;
      if (at({"choices", "#0", "delta", "content"})) {
        out.text = std::move(text);
        have_delta = true;
      } else if (at({"choices", "#0", "message", "content"}) && !have_delta) {
        out.text = std::move(text);
      } else if (at({"error", "message"}) || at({"error"})) {
        out.error = std::move(text);
      }
      return true;
    }
    if (c == 't') return literal("true");
    if (c == 'f') return literal("false");
    if (c == 'n') return literal("null");
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    return fail("not a JSON value");
  }
};

bool endsWithTerminator(const std::string& s) {
  if (s.empty()) return false;
  const char c = s.back();
  if (c == '.' || c == '!' || c == '?') return true;
  return s.size() >= 3 && s.compare(s.size() - 3, 3, "\xE2\x80\xA6") == 0;  // …
}

// Adds one character to the sentence being built; a finished sentence goes to `emit`.
template <class Emit>
void addChar(std::string& current, char c, Emit&& emit) {
  if (c == '\n' || (isSpace(c) && endsWithTerminator(current))) {
    if (!current.empty()) emit(std::move(current));
    current.clear();
    return;
  }
  current += c;
}

// The sentence made fit to say: control characters as spaces, runs of spaces one, trimmed, mood
// tags that came later than the start left out.
std::string cleaned(std::string_view raw) {
  std::string out;
  for (size_t k = 0; k < raw.size(); ++k) {
    if (raw[k] == '[' && raw.size() - k >= 5) {
      std::string head;
      for (size_t m = k + 1; m < k + 5; ++m)
        head += lower(raw[m]);
      const size_t close = raw.find(']', k);
      if (head == "mood" && close != std::string_view::npos && close - k <= kMaxMoodTag) {
        k = close;
        continue;
      }
    }
    const auto u = static_cast<unsigned char>(raw[k]);
    const char c = u < 0x20 || u == 0x7f ? ' ' : raw[k];
    if (c == ' ' && (out.empty() || out.back() == ' ')) continue;
    out += c;
  }
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  return out;
}

}  // namespace

bool SseLines::feed(std::string_view bytes,
                    const std::function<bool(std::string_view data)>& on_data) {
  for (const char c : bytes) {
    if (c != '\n') {
      if (pending_.size() >= max_line_) return false;
      pending_ += c;
      continue;
    }
    std::string_view line = pending_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.substr(0, 5) == "data:") {
      line.remove_prefix(5);
      if (!line.empty() && line.front() == ' ') line.remove_prefix(1);
      if (!on_data(line)) {
        pending_.clear();
        return false;
      }
    }
    pending_.clear();
  }
  return true;
}

base::Result<ChatDelta> chatDelta(std::string_view json) {
  if (json.size() > kMaxJsonBytes) {
    base::Error e = base::plainError("the event is over 1 MB");
    e.column = 1;
    return e;
  }
  JsonReader r;
  r.s = json;
  if (r.value(0)) {
    r.skipSpace();
    if (r.i < json.size()) r.fail("text after the JSON value");
  }
  if (r.failure) {
    base::Error e = base::plainError(r.failure);
    e.column = static_cast<int>(r.i + 1);  // the byte where reading stopped
    return e;
  }
  return std::move(r.out);
}

std::optional<std::string> moodWord(std::string_view word) {
  std::string w;
  for (const char c : word)
    w += lower(c);
  static const std::array<std::pair<const char*, const char*>, 21> kWords = {{
      {"joy", "joy"},           {"happy", "joy"},          {"happiness", "joy"},
      {"sadness", "sadness"},   {"sad", "sadness"},        {"anger", "anger"},
      {"angry", "anger"},       {"fear", "fear"},          {"afraid", "fear"},
      {"scared", "fear"},       {"disgust", "disgust"},    {"disgusted", "disgust"},
      {"surprise", "surprise"}, {"surprised", "surprise"}, {"neutral", "neutral"},
      {"calm", "neutral"},      {"none", "neutral"},       {"joyful", "joy"},
      {"fearful", "fear"},      {"sorrow", "sadness"},     {"amazed", "surprise"},
  }};
  for (const auto& [from, to] : kWords)
    if (w == from) return std::string(to);
  return std::nullopt;
}

void ReplyAssembler::decideMood(bool at_end) {
  size_t start = 0;
  while (start < head_.size() && isSpace(head_[start]))
    ++start;
  const std::string_view t = std::string_view(head_).substr(start);
  if (t.empty() && !at_end) return;
  Mood neutral{"neutral", 0.0f};
  std::string_view rest = head_;
  if (!t.empty() && t.front() == '[') {
    const size_t close = t.find(']');
    if (close == std::string_view::npos && t.size() <= kMaxMoodTag && !at_end) return;
    std::string inner;
    if (close != std::string_view::npos) {
      for (const char c : t.substr(1, close - 1))
        inner += lower(c);
    }
    if (inner.compare(0, 4, "mood") == 0) {
      size_t k = 4;
      while (k < inner.size() && (isSpace(inner[k]) || inner[k] == ':' || inner[k] == '='))
        ++k;
      size_t end = k;
      while (end < inner.size() && inner[end] >= 'a' && inner[end] <= 'z')
        ++end;
      mood_ = neutral;
      if (const auto emotion = moodWord(std::string_view(inner).substr(k, end - k))) {
        mood_ = Mood{*emotion, *emotion == "neutral" ? 0.0f : 0.7f};
        const std::string number = inner.substr(end);
        char* stop = nullptr;
        const float v = std::strtof(number.c_str(), &stop);
        if (stop != number.c_str() && v >= 0.0f && v <= 1.0f && *emotion != "neutral") {
          mood_->intensity = v;
        }
      }
      rest = t.substr(close + 1);
    }
  }
  if (!mood_) mood_ = neutral;
  const std::string left(rest);
  head_.clear();
  for (const char c : left)
    addChar(current_, c, [this](std::string s) { emit(std::move(s)); });
}

void ReplyAssembler::emit(std::string sentence) {
  std::string s = cleaned(sentence);
  if (s.empty()) return;
  if (!text_.empty()) text_ += ' ';
  text_ += s;
  if (sink_) sink_(s, mood_);
}

namespace {
constexpr size_t kMaxHold = 300;  // a tag or a link longer than this is text
bool isTagStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '/' || c == '!' || c == '?';
}
}  // namespace

void SpokenText::flushHold(std::string& out) {
  const std::string h = std::move(hold_);
  hold_.clear();
  // Held marks that turned out to be text: '<' alone, a '[' without "](", a '-' not a bullet.
  out += h;
}

void SpokenText::put(char c, std::string& out) {
  if (in_think_) {
    think_tail_ += static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c);
    if (think_tail_.size() > 11) think_tail_.erase(0, think_tail_.size() - 11);
    const auto ends = [&](std::string_view tag) {
      return think_tail_.size() >= tag.size() &&
             think_tail_.compare(think_tail_.size() - tag.size(), tag.size(), tag) == 0;
    };
    if (ends("</think>") || ends("</thinking>")) {
      in_think_ = false;
      think_tail_.clear();
    }
    return;
  }
  if (!hold_.empty()) {
    const char h = hold_[0];
    if (h == '<') {
      if (hold_.size() == 1 && !isTagStart(c)) {
        flushHold(out);  // "a < b"
      } else if (c == '>') {
        // The tag's name, lower case, without '/': <think> starts what is dropped; <br>, <p>,
        // <break/> and the like part words; the rest (<b>, <speak>) just go.
        std::string name;
        for (size_t k = 1; k < hold_.size() && name.size() < 8; ++k) {
          const char t = hold_[k];
          if (t == '/' && name.empty()) continue;
          if (!std::isalpha(static_cast<unsigned char>(t))) break;
          name += static_cast<char>(t >= 'A' && t <= 'Z' ? t + 32 : t);
        }
        const bool closing = hold_.size() > 1 && hold_[1] == '/';
        hold_.clear();
        if ((name == "think" || name == "thinking") && !closing) in_think_ = true;
        const char before = out.empty() ? last_ : out.back();
        if ((name == "br" || name == "p" || name == "div" || name == "li" || name == "break" ||
             name == "s") &&
            before != ' ' && before != '\n')
          out += ' ';
        return;
      } else if (hold_.size() < kMaxHold) {
        hold_ += c;
        return;
      } else {
        flushHold(out);
      }
    } else if (h == '[') {
      if (c == '(' && hold_.back() == ']') {
        // [text](url): the text is said, the address is not.
        const std::string text = hold_.substr(1, hold_.size() - 2);
        hold_.clear();
        for (const char t : text)
          put(t, out);
        link_text_ = true;
        return;
      }
      if (hold_.back() == ']' || hold_.size() >= kMaxHold || c == '\n') {
        flushHold(out);
      } else {
        hold_ += c;
        return;
      }
    } else if (h == '-' || h == '+') {  // a bullet only when a blank follows
      if (c == ' ') {
        hold_.clear();
        return;
      }
      flushHold(out);
    } else if (h == '~' || h == '_') {  // ~~ and __ are marks, one alone is text
      if (c == h) {
        hold_.clear();
        return;
      }
      flushHold(out);
    }
  }
  if (link_text_) {
    if (c == ')' || c == '\n' || c == ' ') link_text_ = false;
    if (c != '\n') return;
  }
  if (line_start_) {
    if (c == ' ' || c == '\t') {
      if (!skip_blank_) out += c;
      return;
    }
    if (c == '#' || c == '>' || c == '*') {  // a heading, a quote, a bullet, and blanks after
      skip_blank_ = true;
      return;
    }
    if (c == '-' || c == '+') {
      hold_ = std::string(1, c);
      return;
    }
    line_start_ = false;
    skip_blank_ = false;
  }
  switch (c) {
    case '\n':
      line_start_ = true;
      out += c;
      break;
    case '*':
    case '`':
      break;
    case '<':
    case '[':
      hold_ = std::string(1, c);
      break;
    case '~':
    case '_':
      hold_ = std::string(1, c);
      break;
    default:
      out += c;
  }
}

std::string SpokenText::add(std::string_view piece) {
  std::string bytes = std::move(utf8_);
  utf8_.clear();
  bytes.append(piece);
  std::string out;
  for (size_t i = 0; i < bytes.size();) {
    const auto b = static_cast<unsigned char>(bytes[i]);
    if (b < 0x80) {
      put(bytes[i++], out);
      continue;
    }
    uint32_t cp = 0;
    const size_t len = base::utf8::decode(bytes, i, cp);
    if (len == 0) {
      // Cut at the end of this piece: wait for the rest (a lead byte and continuations only).
      const size_t want = base::utf8::leadLength(b);
      bool prefix = want > 1 && i + want > bytes.size();
      for (size_t k = i + 1; prefix && k < bytes.size(); ++k)
        prefix = base::utf8::isContinuation(static_cast<unsigned char>(bytes[k]));
      if (prefix && b >= 0xc2 && b <= 0xf4) {
        utf8_ = bytes.substr(i);
        break;
      }
      for (const char c : std::string_view("\xef\xbf\xbd"))  // U+FFFD
        put(c, out);
      ++i;
      continue;
    }
    if (cp >= 0x80 && cp <= 0x9f) {  // C1 controls
      i += len;
      continue;
    }
    for (size_t k = 0; k < len; ++k)
      put(bytes[i + k], out);
    i += len;
  }
  if (!out.empty()) last_ = out.back();
  return out;
}

std::string SpokenText::finish() {
  std::string out;
  if (!utf8_.empty()) {
    utf8_.clear();
    for (const char c : std::string_view("\xef\xbf\xbd"))
      put(c, out);
  }
  if (in_think_) return out;
  if (!hold_.empty() && hold_[0] == '<' && hold_.size() > 1) {
    hold_.clear();  // an unclosed tag
  } else {
    flushHold(out);
  }
  return out;
}

bool ReplyAssembler::add(std::string_view raw) {
  if (cut_) return false;
  addClean(spoken_.add(raw));
  return !cut_;
}

void ReplyAssembler::addClean(std::string_view text) {
  if (cut_) return;
  const size_t n = base::utf8::cut(text, max_bytes_ - kept_).size();  // not inside a character
  if (n < text.size()) cut_ = true;
  kept_ += n;
  const std::string_view piece = text.substr(0, n);
  if (!mood_) {
    head_.append(piece);
    decideMood(false);
  } else {
    for (const char c : piece)
      addChar(current_, c, [this](std::string s) { emit(std::move(s)); });
  }
}

void ReplyAssembler::finish() {
  addClean(spoken_.finish());
  if (!mood_) decideMood(true);
  if (!current_.empty()) emit(std::move(current_));
  current_.clear();
}

std::vector<std::string> sentences(std::string_view text) {
  std::vector<std::string> out;
  std::string current;
  const auto emit = [&](std::string s) {
    std::string c = cleaned(s);
    if (!c.empty()) out.push_back(std::move(c));
  };
  for (const char c : text)
    addChar(current, c, emit);
  if (!current.empty()) emit(std::move(current));
  return out;
}

}  // namespace toon::dialog
