// Bot::check: what loading alone does not find — categories that srai to themselves or through a
// cycle, patterns that normalised input can never meet, templates that echo the user's words
// without <person>.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <functional>

#include "impl.h"
#include "text.h"

namespace toon::dialog {
namespace {

// A word no input holds, standing for whatever a wildcard caught.
constexpr const char* kProbe = "TOONFACECHECKPROBE";

bool isWildcard(const std::string& t) {
  return t == "*" || t == "_" || t == "#" || t == "^";
}

// The pattern, that and topic of a category's path ("P <THAT> T <TOPIC> O").
struct PathParts {
  std::vector<std::string> pattern, that, topic;
};
PathParts partsOf(const std::string& path) {
  PathParts p;
  std::vector<std::string>* part = &p.pattern;
  for (const std::string& w : text::words(path)) {
    if (w == "<THAT>") {
      part = &p.that;
    } else if (w == "<TOPIC>") {
      part = &p.topic;
    } else {
      part->push_back(w);
    }
  }
  return p;
}

// The text an <srai> asks for, with every star as kProbe; nullopt when it depends on more than
// the stars (a predicate, a condition, a random choice).
std::optional<std::string> probeText(const std::vector<TNode>& nodes) {
  std::string out;
  for (const TNode& n : nodes) {
    switch (n.tag) {
      case Tag::text:
        out += n.text;
        break;
      case Tag::star:
      case Tag::thatstar:
      case Tag::topicstar:
        out += std::string(" ") + kProbe + " ";
        break;
      case Tag::person:
      case Tag::person2:
      case Tag::gender:
      case Tag::uppercase:
      case Tag::lowercase:
      case Tag::formal:
      case Tag::sentence: {
        std::optional<std::string> inner =
            n.children.empty() ? std::optional<std::string>(std::string(" ") + kProbe + " ")
                               : probeText(n.children);
        if (!inner) return std::nullopt;
        out += *inner;
        break;
      }
      default:
        return std::nullopt;
    }
  }
  return out;
}

// Calls `f` with each <srai> (and <sr/>, as its text) a template evaluates, outside <learn>.
void eachSrai(const TNode& n, const std::function<void(const std::optional<std::string>&)>& f) {
  if (n.tag == Tag::learn || n.tag == Tag::learnf) return;
  if (n.tag == Tag::srai) f(probeText(n.children));
  if (n.tag == Tag::sr) f(std::string(kProbe));
  for (const TNode& c : n.children)
    eachSrai(c, f);
  for (const Attr& a : n.attrs) {
    for (const TNode& c : a.nodes)
      eachSrai(c, f);
  }
}

// Whether the template says a star that a wildcard caught, outside <person>: the star indices
// (1-based) of the pattern's wildcards are in `wild`.
bool echoes(const TNode& n, const std::vector<bool>& wild, bool quiet) {
  switch (n.tag) {
    case Tag::person:
    case Tag::person2:
    case Tag::srai:
    case Tag::sr:
    case Tag::set:
    case Tag::think:
    case Tag::learn:
    case Tag::learnf:
    case Tag::map:
    case Tag::oob:
      quiet = true;
      break;
    case Tag::star: {
      if (quiet || !n.children.empty()) break;
      size_t index = 1;
      for (const Attr& a : n.attrs) {
        if (a.name == "index" && !a.dynamic) index = std::strtoul(a.literal.c_str(), nullptr, 10);
      }
      if (index >= 1 && index <= wild.size() && wild[index - 1]) return true;
      break;
    }
    default:
      break;
  }
  for (const TNode& c : n.children) {
    if (echoes(c, wild, quiet)) return true;
  }
  return false;
}

}  // namespace

std::vector<LoadProblem> Bot::check() const {
  const Impl& b = *impl_;
  std::vector<LoadProblem> out;
  const size_t n = b.categories.size();
  std::vector<bool> live(n, false);
  for (size_t i = 0; i < n; ++i)
    live[i] = b.categories[i].learned == 0 && !b.categories[i].file.empty();
  // Patterns normalised input cannot meet, and echoes without <person>.
  for (size_t i = 0; i < n; ++i) {
    if (!live[i]) continue;
    const Category& c = b.categories[i];
    const PathParts parts = partsOf(c.path);
    std::vector<bool> wild;
    std::vector<std::string> run;
    auto flush = [&] {
      if (run.empty()) return;
      const std::string literal = text::join(run);
      const std::string after = text::upper(b.fitWords(b.normal.apply(text::lower(literal))));
      if (after != literal) {
        out.push_back({c.file, c.line,
                       "the pattern's \"" + literal +
                           "\" can never match: normalised input says \"" + after + "\"",
                       true});
      }
      run.clear();
    };
    for (const std::string& t : parts.pattern) {
      if (isWildcard(t) || t.rfind("<set>", 0) == 0) {
        flush();
        wild.push_back(isWildcard(t));
      } else {
        run.push_back(t[0] == '$' ? t.substr(1) : t);
      }
    }
    flush();
    if (echoes(b.templates[c.tmpl], wild, false)) {
      out.push_back({c.file, c.line,
                     "the template says the user's words (<star/>) without <person>: \"my\" "
                     "would come back as \"my\", not \"your\"",
                     true});
    }
  }
  // <srai> to itself, or through a cycle: each srai's text (stars as a probe word) is matched as
  // an input would be, and the categories it reaches are followed.
  std::vector<std::vector<uint32_t>> next(n);
  for (size_t i = 0; i < n; ++i) {
    if (!live[i]) continue;
    const Category& c = b.categories[i];
    const PathParts parts = partsOf(c.path);
    std::vector<std::string> topic;
    for (const std::string& t : parts.topic)
      topic.push_back(isWildcard(t) || t.rfind("<set>", 0) == 0 ? kProbe : t);
    eachSrai(b.templates[c.tmpl], [&](const std::optional<std::string>& probe) {
      if (!probe) return;
      const std::vector<std::string> words = text::words(b.fitWords(*probe));
      if (words.empty()) return;
      size_t steps = 0;
      bool too_long = false;
      // (learner 0: the bot's own categories, none a session taught)
      Match m = const_cast<Impl&>(b).match(words, {kProbe}, topic, 0, b.options.limits.match_steps,
                                           steps, too_long);
      if (m.category >= 0 && live[static_cast<size_t>(m.category)])
        next[i].push_back(static_cast<uint32_t>(m.category));
    });
  }
  // Cycles, each reported once at the category where the walk first met it.
  std::vector<uint8_t> state(n, 0);  // 0 new, 1 on the walk, 2 done
  std::vector<uint32_t> stack;
  std::function<void(uint32_t)> walk = [&](uint32_t v) {
    state[v] = 1;
    stack.push_back(v);
    for (uint32_t w : next[v]) {
      if (state[w] == 1) {
        const Category& c = b.categories[v];
        if (w == v) {
          out.push_back({c.file, c.line,
                         "the category <srai>s to itself (" + c.path +
                             "): it can only stop at "
                             "the srai limit",
                         true});
        } else {
          std::string cycle;
          for (auto it = std::find(stack.begin(), stack.end(), w); it != stack.end(); ++it) {
            const Category& k = b.categories[*it];
            cycle += k.path.substr(0, k.path.find(" <THAT>")) + " (" + k.file + ":" +
                     std::to_string(k.line) + ") -> ";
          }
          cycle += b.categories[w].path.substr(0, b.categories[w].path.find(" <THAT>"));
          out.push_back({c.file, c.line, "an <srai> cycle: " + cycle, true});
        }
      } else if (state[w] == 0 && stack.size() < 10000) {
        walk(w);
      }
    }
    stack.pop_back();
    state[v] = 2;
  };
  for (uint32_t v = 0; v < n; ++v) {
    if (live[v] && state[v] == 0) walk(v);
  }
  std::stable_sort(out.begin(), out.end(), [](const LoadProblem& x, const LoadProblem& y) {
    return x.file != y.file ? x.file < y.file : x.line < y.line;
  });
  return out;
}

}  // namespace toon::dialog
