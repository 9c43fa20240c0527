// Template evaluation: every AIML 2.0 element the interpreter supports.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "date_time.h"
#include "impl.h"
#include "text.h"
#include "toon/base/atomic_file.h"
#include "toon/base/utf8.h"

namespace toon::dialog {
namespace {

struct Ctx {
  const Match& m;
  std::map<std::string, std::string> vars;  // <set var>/<get var>, this category only
  int depth;
};

std::string eval(const TNode& n, Eval& ev, Ctx& c);

// Text built while answering is cut at Limits::value_bytes, so no variable, star, <srai> or
// reply doubles its way to gigabytes.
void capped(std::string& s, Eval& ev) {
  const size_t cap = ev.bot.options.limits.value_bytes;
  if (s.size() <= cap) return;
  s.resize(base::utf8::cut(s, cap).size());
  notice(ev, "a text grew past " + std::to_string(cap) + " bytes; cut (limit)");
}

std::string evalAll(const std::vector<TNode>& nodes, Eval& ev, Ctx& c) {
  std::string out;
  for (const TNode& n : nodes) {
    out += eval(n, ev, c);
    if (out.size() > ev.bot.options.limits.value_bytes) {
      capped(out, ev);
      break;
    }
  }
  return out;
}

// Whether the reply has run past Limits::reply_ms; the first time, stops it with a notice. The
// clock starts at the first call (after 256 template steps or at the first <srai>), so the
// short replies that are most replies never read it.
bool outOfTime(Eval& ev) {
  const auto now = std::chrono::steady_clock::now();
  if (ev.deadline == std::chrono::steady_clock::time_point{}) {
    ev.deadline = now + std::chrono::milliseconds(ev.bot.options.limits.reply_ms);
    return false;
  }
  if (now <= ev.deadline) return false;
  ev.stopped = true;
  notice(ev, "answering took more than " + std::to_string(ev.bot.options.limits.reply_ms) +
                 " ms; stopped (limit)");
  return true;
}

// Whether the reply may go on: false, with a notice, once it has used its steps or its time.
bool budgetLeft(Eval& ev) {
  if (ev.stopped) return false;
  const Limits& limits = ev.bot.options.limits;
  if (++ev.eval_steps > limits.eval_steps) {
    ev.stopped = true;
    notice(ev, "answering took more than " + std::to_string(limits.eval_steps) +
                   " template steps; stopped (limit)");
    return false;
  }
  return (ev.eval_steps & 255) != 0 || !outOfTime(ev);
}

// A non-negative integer attribute such as index="3": nullopt unless all digits; past size_t,
// the largest size_t (out of any range it indexes).
std::optional<size_t> count(std::string_view s) {
  size_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (end != s.data() + s.size() || s.empty()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return SIZE_MAX;
  if (ec != std::errc()) return std::nullopt;
  return v;
}

const Attr* findAttr(const TNode& n, std::string_view name) {
  for (const Attr& a : n.attrs) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::optional<std::string> attr(const TNode& n, std::string_view name, Eval& ev, Ctx& c) {
  const Attr* a = findAttr(n, name);
  if (a == nullptr) return std::nullopt;
  return a->dynamic ? text::collapse(evalAll(a->nodes, ev, c)) : a->literal;
}

int indexAttr(const TNode& n, Eval& ev, Ctx& c, int fallback = 1) {
  const std::optional<std::string> s = attr(n, "index", ev, c);
  if (!s) return fallback;
  const std::optional<size_t> v = count(text::collapse(*s));
  if (!v || *v < 1) return fallback;
  return static_cast<int>(std::min<size_t>(*v, 1000000));  // past any history: ""
}

std::string defaultOf(const Bot::Impl& bot, const char* property) {
  auto it = bot.properties.find(property);
  return it != bot.properties.end() ? it->second : "unknown";
}

std::string predicate(Eval& ev, const std::string& name) {
  const std::string key = text::lower(name);
  if (auto it = ev.session.predicates.find(key); it != ev.session.predicates.end())
    return it->second;
  if (auto it = ev.bot.predicate_defaults.find(key); it != ev.bot.predicate_defaults.end())
    return it->second;
  return defaultOf(ev.bot, "default-get");
}

// Whether `words` fit `pattern` (AIML 1.0.1's simple pattern expression): words, case and
// punctuation aside; * and _ stand for one or more words, # and ^ for zero or more.
// Dynamic programming over (pattern token, word): O(tokens × words), no backtracking.
bool patternFits(const std::vector<std::string>& pattern, const std::vector<std::string>& words) {
  std::vector<char> fit(words.size() + 1, 0), next(words.size() + 1, 0);
  fit[0] = 1;  // no tokens fit no words
  for (const std::string& t : pattern) {
    const bool wild = t == "*" || t == "_" || t == "#" || t == "^";
    const bool empty_ok = t == "#" || t == "^";
    std::fill(next.begin(), next.end(), 0);
    bool reach = false;  // some j' < j (or ≤ j for #, ^) with fit[j']
    for (size_t j = 0; j <= words.size(); ++j) {
      if (wild) {
        if (empty_ok && fit[j]) reach = true;
        next[j] = reach ? 1 : 0;
        if (!empty_ok && fit[j]) reach = true;
      } else if (j > 0 && fit[j - 1] && words[j - 1] == t) {
        next[j] = 1;
      }
    }
    fit.swap(next);
  }
  return fit[words.size()] != 0;
}

// A condition's value: "*" alone means bound; else a pattern the value must fit.
bool conditionHolds(const Bot::Impl& bot, const std::string& actual, bool bound,
                    const std::string& value) {
  const std::string v = text::collapse(value);
  if (v == "*") return bound;
  if (v.find_first_of("*_#^") == std::string::npos)  // the common case: plain words
    return text::upper(text::collapse(actual)) == text::upper(v) ||
           text::upper(bot.fitWords(actual)) == text::upper(bot.fitWords(v));
  return patternFits(bot.patternTokens(v), text::words(text::upper(bot.fitWords(actual))));
}

struct Binding {
  std::string value;
  bool bound = false;
};

Binding lookup(const TNode& n, Eval& ev, Ctx& c) {
  if (std::optional<std::string> var = attr(n, "var", ev, c)) {
    auto it = c.vars.find(text::lower(*var));
    if (it == c.vars.end()) return {defaultOf(ev.bot, "default-get"), false};
    return {it->second, true};
  }
  if (std::optional<std::string> name = attr(n, "name", ev, c)) {
    const std::string key = text::lower(*name);
    if (auto it = ev.session.predicates.find(key); it != ev.session.predicates.end())
      return {it->second, true};
    return {predicate(ev, key), false};
  }
  return {"", false};
}

bool hasLoop(const TNode& li) {
  for (const TNode& ch : li.children) {
    if (ch.tag == Tag::loop) return true;
  }
  return false;
}

std::string condition(const TNode& n, Eval& ev, Ctx& c) {
  const bool named = findAttr(n, "name") != nullptr || findAttr(n, "var") != nullptr;
  // Form 1: name and value on the element.
  if (named && findAttr(n, "value") != nullptr) {
    const Binding b = lookup(n, ev, c);
    return conditionHolds(ev.bot, b.value, b.bound, *attr(n, "value", ev, c))
               ? evalAll(n.children, ev, c)
               : "";
  }
  // Forms 2 and 3: the first <li> that holds; <loop/> in it evaluates the condition again.
  std::string out;
  for (int pass = 0;; ++pass) {
    if (pass == ev.bot.options.limits.loop_iterations) {
      notice(ev, "a <condition> looped " + std::to_string(pass) + " times; stopped (limit)");
      return out;
    }
    const TNode* chosen = nullptr;
    for (const TNode& li : n.children) {
      if (li.tag != Tag::li) continue;
      const bool li_named = findAttr(li, "name") != nullptr || findAttr(li, "var") != nullptr;
      const std::optional<std::string> value = attr(li, "value", ev, c);
      if (!value) {  // the default item
        chosen = &li;
        break;
      }
      const Binding b = li_named ? lookup(li, ev, c) : (named ? lookup(n, ev, c) : Binding{});
      if ((li_named || named) && conditionHolds(ev.bot, b.value, b.bound, *value)) {
        chosen = &li;
        break;
      }
    }
    if (chosen == nullptr) return out;
    out += evalAll(chosen->children, ev, c);
    capped(out, ev);
    if (!hasLoop(*chosen) || ev.stopped) return out;
  }
}

std::string starOf(const std::vector<std::string>& stars, int index) {
  return index >= 1 && static_cast<size_t>(index) <= stars.size()
             ? stars[static_cast<size_t>(index - 1)]
             : "";
}

// Content, or <star/> where the element is empty (person, person2, gender, sr), with its blanks
// collapsed: the substitutions' rules (" he ") are written for single spaces, and an indented
// <gender>\n  <star/>\n</gender> must swap the same words as the one-line form.
std::string contentOrStar(const TNode& n, Eval& ev, Ctx& c) {
  if (n.children.empty()) return starOf(c.m.stars, 1);
  return text::collapse(evalAll(n.children, ev, c));
}

std::string formatTime(std::time_t t, const std::string& format, bool java) {
  std::tm tm{};
  localtime_r(&t, &tm);
  if (java) return javaDate(tm, format);
  char buf[256];
  // The format comes from the AIML author by design; strftime only formats, it reads no arguments.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  const size_t n = std::strftime(buf, sizeof buf, format.c_str(), &tm);
#pragma GCC diagnostic pop
  return std::string(buf, n);
}

// <interval>: from and to read with `format` (strftime) or else `jformat` (Java), whichever
// reads both — the same preference as <date> — then counted by the calendar.
std::string interval(const TNode& n, Eval& ev, Ctx& c) {
  std::vector<std::string> formats;
  const std::optional<std::string> format = attr(n, "format", ev, c);
  const std::optional<std::string> jformat = attr(n, "jformat", ev, c);
  if (format) formats.push_back(*format);
  if (jformat) {
    if (std::optional<std::string> f = strptimeFormat(*jformat)) formats.push_back(*f);
  }
  if (!format && !jformat) formats.emplace_back("%B %d, %Y");
  const std::string from = text::collapse(attr(n, "from", ev, c).value_or(""));
  const std::string to = text::collapse(attr(n, "to", ev, c).value_or(""));
  for (const std::string& f : formats) {
    const std::optional<std::tm> a = parsedTime(from, f);
    const std::optional<std::tm> b = parsedTime(to, f);
    if (a && b) {
      const std::string style =
          text::lower(text::collapse(attr(n, "style", ev, c).value_or("days")));
      return std::to_string(calendarInterval(*a, *b, style));
    }
  }
  return "unknown";
}

std::string plural(const std::string& w) {
  if (w.empty()) return w;
  const std::string u = text::lower(w);
  if (u.size() > 1 && u.back() == 'y' &&
      std::string("aeiou").find(u[u.size() - 2]) == std::string::npos) {
    return w.substr(0, w.size() - 1) + "ies";
  }
  if (u.back() == 's' || u.back() == 'x' || u.back() == 'z' ||
      (u.size() > 1 && (u.substr(u.size() - 2) == "ch" || u.substr(u.size() - 2) == "sh"))) {
    return w + "es";
  }
  return w + "s";
}

std::string singular(const std::string& w) {
  const std::string u = text::lower(w);
  if (u.size() > 3 && u.substr(u.size() - 3) == "ies") return w.substr(0, w.size() - 3) + "y";
  if (u.size() > 2 && (u.substr(u.size() - 2) == "es") &&
      (u.size() > 3 &&
       (u[u.size() - 3] == 's' || u[u.size() - 3] == 'x' || u[u.size() - 3] == 'h'))) {
    return w.substr(0, w.size() - 2);
  }
  if (u.size() > 1 && u.back() == 's') return w.substr(0, w.size() - 1);
  return w;
}

// The digits of a non-negative decimal plus or minus one, on the digits themselves: any length,
// no overflow. `digits` has no sign and no leading zeros (but "0").
std::string stepDigits(std::string digits, bool up) {
  size_t i = digits.size();
  if (up) {
    while (i > 0 && digits[i - 1] == '9')
      digits[--i] = '0';
    if (i == 0) return "1" + digits;
    ++digits[i - 1];
    return digits;
  }
  while (i > 0 && digits[i - 1] == '0')
    digits[--i] = '9';
  --digits[i - 1];  // digits > 0, so a non-zero digit was found
  const size_t first = digits.find_first_not_of('0');
  return first == std::string::npos ? "0" : digits.substr(first);
}

// successor / predecessor of an integer ("-3", "41", a hundred digits): nullopt if `s` is not one.
std::optional<std::string> decimalStep(const std::string& s, bool up) {
  const bool negative = !s.empty() && s[0] == '-';
  std::string digits = s.substr(negative ? 1 : 0);
  if (digits.empty() ||
      !std::all_of(digits.begin(), digits.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
    return std::nullopt;
  }
  const size_t first = digits.find_first_not_of('0');
  digits = first == std::string::npos ? "0" : digits.substr(first);
  if (digits == "0") return up ? "1" : "-1";
  if (!negative) return stepDigits(digits, up);
  const std::string m = stepDigits(digits, !up);  // -(m ∓ 1)
  return m == "0" ? m : "-" + m;
}

std::string mapLookup(const TNode& n, Eval& ev, Ctx& c) {
  const std::string name = text::lower(attr(n, "name", ev, c).value_or(""));
  const std::string key = text::collapse(evalAll(n.children, ev, c));
  if (name == "successor" || name == "predecessor") {
    if (std::optional<std::string> v = decimalStep(key, name == "successor")) return *v;
  }
  if (auto it = ev.bot.maps.find(name); it != ev.bot.maps.end()) {
    if (auto v = it->second.find(text::upper(key)); v != it->second.end()) return v->second;
  }
  if (name == "plural") return plural(key);
  if (name == "singular") return singular(key);
  return defaultOf(ev.bot, "default-map");
}

// The text of a learned category's part: words, with <eval> evaluated now.
std::string partText(const TNode& part, Eval& ev, Ctx& c) {
  std::string out;
  for (const TNode& ch : part.children) {
    if (ch.tag == Tag::text) {
      out += ch.text;
    } else if (ch.tag == Tag::eval) {
      out += " " + ev.bot.fitWords(evalAll(ch.children, ev, c)) + " ";
    } else if (ch.tag == Tag::set) {
      out += " <set>" + text::lower(text::collapse(evalAll(ch.children, ev, c))) + " ";
    } else if (ch.tag == Tag::bot) {
      out += " " +
             ev.bot.fitWords(ev.bot.properties[text::lower(attr(ch, "name", ev, c).value_or(""))]) +
             " ";
    }
  }
  return out;
}

// A template copied for a learned category: <eval> parts evaluated now, the rest kept.
TNode frozen(const TNode& n, Eval& ev, Ctx& c) {
  if (n.tag == Tag::eval) {
    TNode t;
    t.tag = Tag::text;
    t.text = evalAll(n.children, ev, c);
    return t;
  }
  TNode copy = n;
  copy.children.clear();
  for (const TNode& ch : n.children)
    copy.children.push_back(frozen(ch, ev, c));
  return copy;
}

// A learned pattern, that or topic as AIML: its tokens, <set> tokens as elements, escaped.
std::string patternAiml(const std::vector<std::string>& tokens) {
  std::string out;
  for (const std::string& t : tokens) {
    if (!out.empty()) out += ' ';
    out += t.rfind("<set>", 0) == 0 ? "<set>" + xmlEscaped(t.substr(5)) + "</set>" : xmlEscaped(t);
  }
  return out;
}

// Writes the learnf categories to FOLDER/learnf.aiml, all at once (a temporary file renamed).
void saveLearnf(Eval& ev) {
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<aiml version=\"2.0\">\n";
  for (const std::string& x : ev.bot.learnf_categories)
    xml += x + "\n";
  xml += "</aiml>\n";
  const std::string path = ev.bot.options.learnf_folder + "/learnf.aiml";
  if (const base::Status saved = base::writeFileAtomic(path, xml); !saved) {
    notice(ev, "<learnf> could not write " + path + ": " + saved.error().message);
  }
}

std::string learn(const TNode& n, Eval& ev, Ctx& c, bool to_file) {
  const Limits& limits = ev.bot.options.limits;
  bool wrote = false;
  for (const TNode& cat : n.children) {
    if (cat.tag != Tag::category) continue;
    std::vector<std::string> pattern, that, topic;
    TNode tmpl;
    tmpl.tag = Tag::template_;
    for (const TNode& part : cat.children) {
      if (part.tag == Tag::pattern) pattern = ev.bot.patternTokens(partText(part, ev, c));
      if (part.tag == Tag::that) that = ev.bot.patternTokens(partText(part, ev, c));
      if (part.tag == Tag::topic) topic = ev.bot.patternTokens(partText(part, ev, c));
      if (part.tag == Tag::template_) {
        for (const TNode& ch : part.children)
          tmpl.children.push_back(frozen(ch, ev, c));
      }
    }
    if (pattern.empty() || ev.stopped) continue;
    // AIML 2.0: what learnf keeps is the category as learned, <eval> parts evaluated and the
    // rest still AIML, so a reloaded bot answers as this one does.
    std::string xml;
    if (to_file) {
      xml = "<category><pattern>" + patternAiml(pattern) + "</pattern>";
      if (!that.empty()) xml += "<that>" + patternAiml(that) + "</that>";
      if (!topic.empty()) xml += "<topic>" + patternAiml(topic) + "</topic>";
      xml += aimlText(tmpl) + "</category>";
    }
    // <learn> teaches this session alone; <learnf> every session (it goes into the bot's file).
    static std::atomic<uint64_t> next_learner{1};
    if (ev.session.learner == 0) ev.session.learner = next_learner++;
    const uint64_t id = ev.bot.learnCategory(pattern, that, topic, std::move(tmpl),
                                             to_file ? 0 : ev.session.learner);
    if (id == 0) {
      notice(ev, "the bot has learned " + std::to_string(limits.learned_nodes) +
                     " graph nodes; <learn> refused (limit)");
      continue;
    }
    ev.session.learned.push_back(id);
    while (ev.session.learned.size() > limits.learned_per_session) {
      ev.bot.forget(ev.session.learned.front());
      ev.session.learned.pop_front();
      notice(ev, "this session learned more than " + std::to_string(limits.learned_per_session) +
                     " categories; the oldest was forgotten (limit)");
    }
    if (to_file) {
      if (ev.bot.learnf_bytes + xml.size() + 1 > limits.learnf_bytes) {
        notice(ev, "learnf.aiml holds " + std::to_string(limits.learnf_bytes) +
                       " bytes; the category was learned but not written (limit)");
        continue;
      }
      ev.bot.learnf_bytes += xml.size() + 1;
      ev.bot.learnf_categories.push_back(std::move(xml));
      wrote = true;
    }
  }
  if (wrote) saveLearnf(ev);
  return "";
}

std::string oob(const TNode& n, Eval& ev, Ctx& c) {
  for (const TNode& ch : n.children) {
    if (ch.tag != Tag::unknown || text::lower(ch.text) != "emotion") continue;
    Mood mood;
    mood.emotion = text::lower(text::collapse(evalAll(ch.children, ev, c)));
    if (const std::optional<std::string> s = attr(ch, "intensity", ev, c)) {
      const double v = std::atof(s->c_str());
      mood.intensity = static_cast<float>(std::clamp(v > 1.0 ? v / 100.0 : v, 0.0, 1.0));
    }
    if (!mood.emotion.empty()) ev.reply.mood = mood;
  }
  return "";  // out of band: never spoken
}

std::string eval(const TNode& n, Eval& ev, Ctx& c) {
  Bot::Impl& bot = ev.bot;
  Session& s = ev.session;
  if (!budgetLeft(ev)) return "";
  // Templates nest at most Limits::template_depth, but <srai> stacks them: bound the whole
  // recursion, so even a sanitizer's larger frames fit the stack.
  if (ev.nesting >= bot.options.limits.eval_depth) {
    ev.stopped = true;
    notice(ev, "templates nested deeper than " + std::to_string(bot.options.limits.eval_depth) +
                   " through <srai>; stopped (limit)");
    return "";
  }
  struct Nested {
    int& n;
    explicit Nested(int& count) : n(++count) {}
    ~Nested() { --n; }
    Nested(const Nested&) = delete;
    Nested& operator=(const Nested&) = delete;
  } nested(ev.nesting);
  switch (n.tag) {
    case Tag::text:
      return n.text;
    case Tag::unknown:
      if (n.text == "br") return " ";
      return evalAll(n.children, ev, c);  // kept as their text; the tag itself is not spoken
    case Tag::template_:
    case Tag::li:
    case Tag::eval:
      return evalAll(n.children, ev, c);
    case Tag::star:
      return starOf(c.m.stars, indexAttr(n, ev, c));
    case Tag::thatstar:
      return starOf(c.m.thatstars, indexAttr(n, ev, c));
    case Tag::topicstar:
      return starOf(c.m.topicstars, indexAttr(n, ev, c));
    case Tag::srai:
      return answer(ev, bot.fitWords(evalAll(n.children, ev, c)), c.depth + 1);
    case Tag::sr:
      return answer(ev, bot.fitWords(starOf(c.m.stars, 1)), c.depth + 1);
    case Tag::get:
      return lookup(n, ev, c).value;
    case Tag::set: {
      const std::string value = text::collapse(evalAll(n.children, ev, c));
      if (std::optional<std::string> var = attr(n, "var", ev, c)) {
        if (value.empty()) {
          c.vars.erase(text::lower(*var));
        } else {
          c.vars[text::lower(*var)] = value;
        }
      } else if (std::optional<std::string> name = attr(n, "name", ev, c)) {
        const std::string key = text::lower(*name);
        if (key == "topic") ev.topic.reset();
        if (value.empty()) {
          s.predicates.erase(key);
        } else if (s.predicates.size() >= bot.options.limits.predicates &&
                   s.predicates.count(key) == 0) {
          notice(ev, "a session holds " + std::to_string(bot.options.limits.predicates) +
                         " predicates; no new one was set (limit)");
        } else {
          s.predicates[key] = value;
        }
      }
      return value;
    }
    case Tag::think:
      evalAll(n.children, ev, c);
      return "";
    case Tag::random: {
      std::vector<const TNode*> items;
      for (const TNode& ch : n.children) {
        if (ch.tag == Tag::li) items.push_back(&ch);
      }
      if (items.empty()) return "";
      std::uniform_int_distribution<size_t> pick(0, items.size() - 1);
      return evalAll(items[pick(bot.rng)]->children, ev, c);
    }
    case Tag::condition:
      return condition(n, ev, c);
    case Tag::loop:
      return "";
    case Tag::person:
      return bot.person.apply(contentOrStar(n, ev, c));
    case Tag::person2:
      return bot.person2.apply(contentOrStar(n, ev, c));
    case Tag::gender:
      return bot.gender.apply(contentOrStar(n, ev, c));
    case Tag::formal:
      return text::formalCase(evalAll(n.children, ev, c));
    case Tag::uppercase:
      return text::upper(evalAll(n.children, ev, c));
    case Tag::lowercase:
      return text::lower(evalAll(n.children, ev, c));
    case Tag::sentence:
      return text::sentenceCase(text::collapse(evalAll(n.children, ev, c)));
    case Tag::explode: {
      std::string out;
      for (char ch : evalAll(n.children, ev, c)) {
        if (text::isBlank(ch)) continue;
        if (!out.empty() && !base::utf8::isContinuation(static_cast<unsigned char>(ch))) out += ' ';
        out += ch;
      }
      return out;
    }
    case Tag::normalize:
      return bot.normal.apply(text::collapse(evalAll(n.children, ev, c)));
    case Tag::denormalize:
      return bot.denormal.apply(text::collapse(evalAll(n.children, ev, c)));
    case Tag::first: {
      const auto w = text::words(evalAll(n.children, ev, c));
      return w.empty() ? "NIL" : w[0];
    }
    case Tag::rest: {
      const auto w = text::words(evalAll(n.children, ev, c));
      return w.size() < 2 ? "NIL" : text::join(w, 1);
    }
    case Tag::date: {
      const std::time_t now = bot.options.now.value_or(std::time(nullptr));
      if (std::optional<std::string> f = attr(n, "format", ev, c))
        return formatTime(now, *f, false);
      if (std::optional<std::string> f = attr(n, "jformat", ev, c))
        return formatTime(now, *f, true);
      return formatTime(now, "%A, %B %e, %Y", false);
    }
    case Tag::interval:
      return interval(n, ev, c);
    case Tag::size:
      return std::to_string(bot.live_categories);
    case Tag::version:
      return "0.1";
    case Tag::program:
      return "toonface AIML 2.0 interpreter 0.1";
    case Tag::id:
      return s.id;
    case Tag::vocabulary:
      return std::to_string(bot.word_ids.size());
    case Tag::input: {
      const auto i = static_cast<size_t>(indexAttr(n, ev, c));
      return i <= s.inputs.size() ? s.inputs[i - 1] : "";
    }
    case Tag::request: {
      // Program AB: index 1 is the previous request (requests[0] is the one being answered).
      const auto i = static_cast<size_t>(indexAttr(n, ev, c));
      return i < s.requests.size() ? s.requests[i] : "";
    }
    case Tag::response: {
      const auto i = static_cast<size_t>(indexAttr(n, ev, c));
      return i <= s.responses.size() ? s.responses[i - 1] : "";
    }
    case Tag::that: {
      // index="n,m": the n-th previous reply, its m-th sentence from the end.
      size_t reply = 1, sentence = 1;
      if (std::optional<std::string> idx = attr(n, "index", ev, c)) {
        const std::string v = text::collapse(*idx);
        const size_t comma = v.find(',');
        reply = std::max<size_t>(count(text::collapse(v.substr(0, comma))).value_or(1), 1);
        if (comma != std::string::npos)
          sentence = std::max<size_t>(count(text::collapse(v.substr(comma + 1))).value_or(1), 1);
      }
      if (reply > s.reply_sentences.size()) return "";
      const auto& sentences = s.reply_sentences[reply - 1];
      return sentence <= sentences.size() ? sentences[sentences.size() - sentence] : "";
    }
    case Tag::map:
      return mapLookup(n, ev, c);
    case Tag::bot: {
      const std::string name = text::lower(attr(n, "name", ev, c).value_or(""));
      auto it = bot.properties.find(name);
      return it != bot.properties.end() ? it->second : defaultOf(bot, "default-property");
    }
    case Tag::learn:
      return learn(n, ev, c, false);
    case Tag::learnf:
      if (bot.options.learnf_folder.empty()) {
        notice(ev, "refused <learnf>: not enabled (Options::learnf_folder); nothing was written");
        return learn(n, ev, c, false);
      }
      return learn(n, ev, c, true);
    case Tag::oob:
      return oob(n, ev, c);
    case Tag::refused:
      if (bot.noticed.first(n.text)) {
        notice(ev, "refused <" + n.text + ">: toonface never runs it");
      }
      return "";
    case Tag::gossip:
      evalAll(n.children, ev, c);
      return "";
    case Tag::category:
    case Tag::pattern:
    case Tag::topic:
      return "";
  }
  return "";
}

}  // namespace

void notice(Eval& ev, const std::string& what) {
  if (std::find(ev.reply.notices.begin(), ev.reply.notices.end(), what) == ev.reply.notices.end()) {
    ev.reply.notices.push_back(what);
  }
}

std::string answer(Eval& ev, const std::string& sentence, int depth) {
  const Limits& limits = ev.bot.options.limits;
  if (ev.stopped) return "";
  if (depth > limits.srai_depth) {
    notice(ev,
           "<srai> nested deeper than " + std::to_string(limits.srai_depth) + "; stopped (limit)");
    return "";
  }
  if (depth > 0 && ++ev.srai_count > limits.srai_per_reply) {
    notice(ev, "more than " + std::to_string(limits.srai_per_reply) +
                   " <srai> in one reply; stopped (limit)");
    return "";
  }
  const std::vector<std::string> words = text::words(sentence);
  if (words.empty()) return "";
  if (!ev.that) {
    ev.that.emplace();
    if (!ev.session.reply_sentences.empty() && !ev.session.reply_sentences.front().empty()) {
      *ev.that = text::words(ev.bot.fitWords(ev.session.reply_sentences.front().back()));
    }
  }
  if (!ev.topic) ev.topic = text::words(ev.bot.fitWords(predicate(ev, "topic")));
  if (ev.match_steps >= limits.reply_match_steps) {
    ev.stopped = true;
    notice(ev, "answering took more than " + std::to_string(limits.reply_match_steps) +
                   " matching steps; stopped (limit)");
    return "";
  }
  if (depth > 0 && outOfTime(ev)) return "";  // sentences are bounded by the steps above
  bool too_long = false;
  size_t steps = 0;
  const Match m = ev.bot.match(
      words, *ev.that, *ev.topic, ev.session.learner,
      std::min(limits.match_steps, limits.reply_match_steps - ev.match_steps), steps, too_long);
  ev.match_steps += steps;
  if (too_long) notice(ev, "matching took too many steps; gave up on one sentence (limit)");
  if (depth == 0) ev.top_category = m.category;
  if (m.category < 0) return "";
  Ctx c{m, {}, depth};
  return eval(ev.bot.templates[ev.bot.categories[static_cast<size_t>(m.category)].tmpl], ev, c);
}

}  // namespace toon::dialog
