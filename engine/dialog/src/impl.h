// The interpreter's insides (private): the graphmaster, templates as trees, the evaluator.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "flat_map.h"
#include "substitution.h"
#include "toon/base/notices.h"
#include "toon/dialog/bot.h"

namespace pugi {
class xml_node;
}

namespace toon::dialog {

// ---- templates -------------------------------------------------------------------------------

enum class Tag : uint8_t {
  text,
  unknown,
  star,
  thatstar,
  topicstar,
  srai,
  sr,
  get,
  set,
  think,
  random,
  li,
  condition,
  loop,
  person,
  person2,
  gender,
  formal,
  uppercase,
  lowercase,
  sentence,
  explode,
  normalize,
  denormalize,
  first,
  rest,
  date,
  interval,
  size,
  version,
  id,
  input,
  request,
  response,
  that,
  map,
  bot,
  learn,
  learnf,
  eval,
  oob,
  refused,
  vocabulary,
  program,
  gossip,
  category,
  pattern,
  template_,
  topic,
};

struct TNode;

// An attribute, written either as name="literal" or as a child element (AIML 2.0) evaluated then.
struct Attr {
  std::string name;
  std::string literal;
  std::vector<TNode> nodes;
  bool dynamic = false;
};

struct TNode {
  Tag tag = Tag::text;
  std::string text;  // text nodes: the text; unknown elements: the element's name
  std::vector<Attr> attrs;
  std::vector<TNode> children;
};

// An XML name without its namespace prefix ("aiml:category" → "category").
inline std::string_view localName(const char* qualified) {
  std::string_view n(qualified);
  const size_t colon = n.find(':');
  return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

// Builds the tree of a template from pugixml nodes; nullopt where elements nest deeper than
// `max_depth` (the tree, its copies and its evaluation recurse, so the depth is capped at load).
std::optional<TNode> templateTree(const pugi::xml_node& element, int max_depth);

// A tree written back as AIML (the inverse of templateTree), text XML-escaped.
std::string aimlText(const TNode& n);
std::string xmlEscaped(std::string_view s);

// ---- the graphmaster ------------------------------------------------------------------------

inline constexpr uint32_t kThatWord = 0;   // the <THAT> marker in a path
inline constexpr uint32_t kTopicWord = 1;  // the <TOPIC> marker
inline constexpr uint32_t kNoWord = 0xffffffff;
inline constexpr uint32_t kPriorityBit = 0x80000000;  // $WORD edges

// A graph node: 24 bytes, so that ALICE's 600,000 nodes stay in 15 MB; its <set> children (rare)
// are a list in Impl::set_edges.
struct GNode {
  uint32_t hash = 0, under = 0, caret = 0, star = 0;  // wildcard children, 0 = none
  int32_t category = -1;
  uint32_t set_edges = 0;  // 1 + index of its first SetEdge, 0 = none
};

// A node's child by a <set> in the pattern, in a list in the order the patterns came.
struct SetEdge {
  uint32_t set = 0;    // into Impl::set_names
  uint32_t child = 0;  // graph node
  uint32_t next = 0;   // 1 + index of the node's next SetEdge, 0 = the last
};

struct Category {
  uint32_t tmpl = 0;  // into Impl::templates
  std::string path;   // for reports
  std::string file;
  int line = 0;
  uint64_t learned = 0;  // the id <learn> gave it; 0 for a category from a file
  uint64_t learner = 0;  // the session that taught it (Session::learner); 0: every session's
};

// Where a learned category sits: its graph node, and the categories it hides and that hide it
// there, so that forgetting it puts back what it replaced.
struct Learned {
  uint32_t node = 0;
  int32_t category = -1;
  int32_t below = -1;     // the category it replaced at its node, or -1
  uint64_t below_id = 0;  // that category's learned id; 0 when it came from a file
  uint64_t above_id = 0;  // the learned category that replaced this one; 0 when none
};

// A wildcard's span in the matched path.
struct Capture {
  uint32_t start = 0, len = 0;
};

struct WordSet {
  std::unordered_set<std::string> phrases;      // upper case, single spaces
  std::unordered_set<std::string> first_words;  // the phrases' first words: most words are in none
  size_t max_words = 1;
};

struct Match {
  int category = -1;
  std::vector<std::string> stars, thatstars, topicstars;
};

struct Bot::Impl {
  Options options;
  std::mt19937 rng;
  // graph
  std::vector<GNode> nodes{1};
  std::vector<SetEdge> set_edges;
  FlatMap edges;          // (node << 32 | word) → child
  WordTable word_ids{2};  // ids 0 and 1 are the <THAT> and <TOPIC> markers
  std::vector<Category> categories;
  std::deque<TNode> templates;  // a deque: <learn> adds while a template is being evaluated
  // learning
  std::unordered_map<uint64_t, Learned> learned;  // by learned id
  std::vector<uint32_t> free_slots;               // category slots of forgotten learned categories
  std::vector<uint32_t> pending_free;  // forgotten while answering: free once the reply is done
  size_t learned_nodes = 0;            // graph nodes learning has added (Limits::learned_nodes)
  size_t learnf_bytes = 0;             // the size of learnf_categories, written
  bool learnf_loaded = false;
  size_t live_categories = 0;
  // data
  std::map<std::string, std::string> properties;  // lower-case keys
  std::map<std::string, std::string> predicate_defaults;
  std::map<std::string, WordSet> sets;                             // lower-case names
  std::vector<std::string> set_names;                              // set index → name
  std::map<std::string, std::map<std::string, std::string>> maps;  // keys upper case
  Substitutions normal, denormal, person, person2, gender;
  std::vector<std::string> splitters{".", "!", "?", "\u3002", "\uff1f", "\uff01"};
  base::NoticesOnce noticed;  // refused elements already reported
  std::vector<std::string> learnf_categories;

  uint32_t wordId(std::string_view upper_word, bool add);
  int setIndex(const std::string& name);
  // Adds a category; returns the index of the category it replaced (same path), or -1.
  // Tokens are upper-case words, the wildcards # _ ^ *, $WORD, or "<set>name".
  int addCategory(const std::vector<std::string>& pattern, const std::vector<std::string>& that,
                  const std::vector<std::string>& topic, TNode tmpl, const std::string& file,
                  int line);
  // The graph node a path ends at, made where missing; `path` gets the path as text.
  uint32_t leafOf(const std::vector<std::string>& pattern, const std::vector<std::string>& that,
                  const std::vector<std::string>& topic, std::string& path);
  // Adds a category taught by <learn> over whatever has its path, and returns its id (never 0),
  // or 0 where learning has added Limits::learned_nodes graph nodes already.
  // `learner`: the session that sees it (Session::learner), 0 for every session (<learnf>).
  uint64_t learnCategory(const std::vector<std::string>& pattern,
                         const std::vector<std::string>& that,
                         const std::vector<std::string>& topic, TNode tmpl, uint64_t learner);
  // The category at graph node `node` that session `learner` sees: the node's own, or where that
  // is another session's learned category, the one it hides; -1 where it sees none.
  int32_t visibleCategory(uint32_t node, uint64_t learner) const;
  // Forgets a learned category (an unknown id is ignored): the one it replaced comes back.
  void forget(uint64_t id);
  // Frees the slots forgotten while answering, for later learning to reuse.
  void freeForgotten();
  void loadLearnf(LoadReport& report);
  // Matches a path within `max_steps` graph steps; `steps` gets the steps taken and `too_long`
  // whether it gave up.
  // Only categories session `learner` sees match (visibleCategory).
  Match match(const std::vector<std::string>& input, const std::vector<std::string>& that,
              const std::vector<std::string>& topic, uint64_t learner, size_t max_steps,
              size_t& steps, bool& too_long);

  // respond pipeline
  std::string fitWords(std::string_view s) const;  // pattern-fitting: upper case, no punctuation
  // The sentences of a text, split at the splitters; `keep_ends`: each keeps the marks that
  // ended it ("Really?"), else they are dropped (input, before pattern-fitting).
  std::vector<std::string> sentences(std::string_view s, bool keep_ends = false) const;
  // A pattern's text as tokens: words upper case without punctuation; # _ ^ * $WORD and
  // "<set>name" kept.
  std::vector<std::string> patternTokens(std::string_view s) const;
  void loadSideFile(const std::string& path, LoadReport& report);
  void loadAiml(const std::string& path, LoadReport& report);
  void loadAimlText(const std::string& data, const std::string& name, LoadReport& report);
};

// The state of answering one input.
struct Eval {
  Bot::Impl& bot;
  Session& session;
  Reply& reply;
  std::chrono::steady_clock::time_point deadline{};  // Limits::reply_ms on; {}: not started
  int srai_count = 0;
  size_t eval_steps = 0;   // template elements evaluated (Limits::eval_steps)
  int nesting = 0;         // elements being evaluated, one inside the other (Limits::eval_depth)
  size_t match_steps = 0;  // graph steps of all matches (Limits::reply_match_steps)
  bool stopped = false;    // a limit of the whole reply was hit: nothing more is evaluated
  int top_category = -1;   // the category the last sentence matched (srai depth 0), or -1
  // The previous reply's last sentence as words, read once for the whole reply (<that>).
  std::optional<std::vector<std::string>> that{};
  // The topic predicate as words, read again after a <set name="topic">.
  std::optional<std::vector<std::string>> topic{};
};

// Evaluates the category matched for `sentence` (already pattern-fitted) at srai depth `depth`.
std::string answer(Eval& ev, const std::string& sentence, int depth);

// Adds `what` to the reply's notices, once.
void notice(Eval& ev, const std::string& what);

}  // namespace toon::dialog
