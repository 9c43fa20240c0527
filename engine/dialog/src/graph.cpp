// The graphmaster: categories as paths of words, matched depth first in AIML 2.0's order.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <atomic>

#include "impl.h"
#include "text.h"

namespace toon::dialog {
namespace {

uint64_t edgeKey(uint32_t node, uint32_t word) {
  return (static_cast<uint64_t>(node) << 32) | word;
}

}  // namespace

uint32_t Bot::Impl::wordId(std::string_view w, bool add) {
  static_assert(WordTable::kMissing == kNoWord, "a missing word is no word");
  return add ? word_ids.intern(w) : word_ids.find(w);
}

int Bot::Impl::setIndex(const std::string& name) {
  const std::string key = text::lower(name);
  for (size_t i = 0; i < set_names.size(); ++i) {
    if (set_names[i] == key) return static_cast<int>(i);
  }
  set_names.push_back(key);
  return static_cast<int>(set_names.size()) - 1;
}

uint32_t Bot::Impl::leafOf(const std::vector<std::string>& pattern,
                           const std::vector<std::string>& that,
                           const std::vector<std::string>& topic, std::string& path) {
  static const std::vector<std::string> kAny{"*"};
  static const std::vector<std::string> kThat{"<THAT>"};
  static const std::vector<std::string> kTopic{"<TOPIC>"};
  const std::vector<std::string>* parts[] = {pattern.empty() ? &kAny : &pattern, &kThat,
                                             that.empty() ? &kAny : &that, &kTopic,
                                             topic.empty() ? &kAny : &topic};
  uint32_t node = 0;
  for (const std::vector<std::string>* part : parts) {
    for (const std::string& t : *part) {
      if (!path.empty()) path += ' ';
      path += t;
      uint32_t GNode::*slot = nullptr;
      if (t.size() == 1) {
        if (t[0] == '#') slot = &GNode::hash;
        if (t[0] == '_') slot = &GNode::under;
        if (t[0] == '^') slot = &GNode::caret;
        if (t[0] == '*') slot = &GNode::star;
      }
      if (slot != nullptr) {
        if (nodes[node].*slot == 0) {
          const auto fresh = static_cast<uint32_t>(nodes.size());
          nodes.emplace_back();  // may move the nodes: index again below
          nodes[node].*slot = fresh;
        }
        node = nodes[node].*slot;
        continue;
      }
      if (t.rfind("<set>", 0) == 0) {
        const auto s = static_cast<uint32_t>(setIndex(t.substr(5)));
        uint32_t prev = 0, e = nodes[node].set_edges;  // 1 + indices into set_edges
        while (e != 0 && set_edges[e - 1].set != s) {
          prev = e;
          e = set_edges[e - 1].next;
        }
        if (e != 0) {
          node = set_edges[e - 1].child;
        } else {
          const auto fresh = static_cast<uint32_t>(nodes.size());
          set_edges.push_back({s, fresh, 0});
          const auto added = static_cast<uint32_t>(set_edges.size());
          (prev == 0 ? nodes[node].set_edges : set_edges[prev - 1].next) = added;
          nodes.emplace_back();  // may move the nodes: index again below
          node = fresh;
        }
        continue;
      }
      uint32_t word = 0;
      if (part == &kThat) {
        word = kThatWord;
      } else if (part == &kTopic) {
        word = kTopicWord;
      } else if (t.size() > 1 && t[0] == '$') {
        word = wordId(std::string_view(t).substr(1), true) | kPriorityBit;
      } else {
        word = wordId(t, true);
      }
      const auto fresh = static_cast<uint32_t>(nodes.size());
      const uint32_t child = edges.findOrInsert(edgeKey(node, word), fresh);
      if (child == fresh) nodes.emplace_back();
      node = child;
    }
  }
  return node;
}

int Bot::Impl::addCategory(const std::vector<std::string>& pattern,
                           const std::vector<std::string>& that,
                           const std::vector<std::string>& topic, TNode tmpl,
                           const std::string& file, int line) {
  std::string path;
  const uint32_t node = leafOf(pattern, that, topic, path);
  const int replaced = nodes[node].category;
  templates.push_back(std::move(tmpl));
  Category c;
  c.tmpl = static_cast<uint32_t>(templates.size() - 1);
  c.path = std::move(path);
  c.file = file;
  c.line = line;
  if (replaced >= 0 && categories[static_cast<size_t>(replaced)].learned == 0) {
    categories[static_cast<size_t>(replaced)] = std::move(c);
  } else if (replaced >= 0) {  // over a learned category: that one stays, hidden, till forgotten
    nodes[node].category = static_cast<int32_t>(categories.size());
    categories.push_back(std::move(c));
  } else {
    nodes[node].category = static_cast<int32_t>(categories.size());
    categories.push_back(std::move(c));
    ++live_categories;
  }
  return replaced;
}

uint64_t Bot::Impl::learnCategory(const std::vector<std::string>& pattern,
                                  const std::vector<std::string>& that,
                                  const std::vector<std::string>& topic, TNode tmpl,
                                  uint64_t learner) {
  static std::atomic<uint64_t> next_id{1};  // unique across bots: a session may meet several
  if (learned_nodes >= options.limits.learned_nodes) return 0;
  const size_t nodes_before = nodes.size();
  std::string path;
  const uint32_t node = leafOf(pattern, that, topic, path);
  learned_nodes += nodes.size() - nodes_before;
  const uint64_t id = next_id++;
  uint32_t slot = 0;
  if (!free_slots.empty()) {
    slot = free_slots.back();
    free_slots.pop_back();
    templates[categories[slot].tmpl] = std::move(tmpl);
  } else {
    templates.push_back(std::move(tmpl));
    slot = static_cast<uint32_t>(categories.size());
    categories.emplace_back();
    categories[slot].tmpl = static_cast<uint32_t>(templates.size() - 1);
  }
  Category& c = categories[slot];
  c.path = std::move(path);
  c.file = "<learn>";
  c.line = 0;
  c.learned = id;
  c.learner = learner;
  Learned l;
  l.node = node;
  l.category = static_cast<int32_t>(slot);
  l.below = nodes[node].category;
  if (l.below >= 0) {
    l.below_id = categories[static_cast<size_t>(l.below)].learned;
    if (auto it = learned.find(l.below_id); it != learned.end()) it->second.above_id = id;
  } else {
    ++live_categories;
  }
  nodes[node].category = l.category;
  learned.emplace(id, l);
  return id;
}

void Bot::Impl::forget(uint64_t id) {
  auto it = learned.find(id);
  if (it == learned.end()) return;
  const Learned l = it->second;
  learned.erase(it);
  if (nodes[l.node].category == l.category) {  // on top: what it hid comes back
    nodes[l.node].category = l.below;
    if (l.below < 0) --live_categories;
    if (auto b = learned.find(l.below_id); b != learned.end()) b->second.above_id = 0;
  } else if (auto a = learned.find(l.above_id); a != learned.end()) {  // hidden: splice it out
    a->second.below = l.below;
    a->second.below_id = l.below_id;
    if (auto b = learned.find(l.below_id); b != learned.end()) b->second.above_id = l.above_id;
  }
  categories[static_cast<size_t>(l.category)].learned = 0;
  pending_free.push_back(static_cast<uint32_t>(l.category));
}

int32_t Bot::Impl::visibleCategory(uint32_t node, uint64_t learner) const {
  int32_t at = nodes[node].category;
  while (at >= 0) {
    const Category& c = categories[static_cast<size_t>(at)];
    if (c.learner == 0 || c.learner == learner) return at;
    const auto it = learned.find(c.learned);
    if (it == learned.end()) return -1;
    at = it->second.below;  // another session's: what it hides
  }
  return -1;
}

void Bot::Impl::freeForgotten() {
  for (uint32_t slot : pending_free) {
    templates[categories[slot].tmpl] = TNode{};
    categories[slot].path.clear();
    free_slots.push_back(slot);
  }
  pending_free.clear();
}

namespace {

// The depth-first search over one path of tokens.
struct Matcher {
  const Bot::Impl& bot;
  const std::vector<uint32_t>& ids;  // word ids of the path (kNoWord for unknown words)
  const std::vector<std::string>& words;
  uint64_t learner;  // the session matching: others' learned categories are not there for it
  std::vector<size_t> part_end;  // for each position, where its part (input/that/topic) ends
  std::vector<Capture> caps;
  size_t steps = 0;
  size_t max_steps;
  bool too_long = false;

  uint32_t edge(uint32_t node, uint32_t word) const { return bot.edges.find(edgeKey(node, word)); }

  bool wild(uint32_t child, size_t pos, size_t min_len, int& out) {
    const size_t limit = pos < ids.size() ? part_end[pos] : pos;
    for (size_t len = min_len; pos + len <= limit; ++len) {
      caps.push_back({static_cast<uint32_t>(pos), static_cast<uint32_t>(len)});
      if (go(child, pos + len, out)) return true;
      caps.pop_back();
    }
    return false;
  }

  bool go(uint32_t node, size_t pos, int& out) {
    if (++steps > max_steps) {
      too_long = true;
      return false;
    }
    const GNode& n = bot.nodes[node];
    if (pos == ids.size() && n.category >= 0) {
      if (const int32_t seen = bot.visibleCategory(node, learner); seen >= 0) {
        out = seen;
        return true;
      }
    }
    const bool word_here = pos < ids.size() && ids[pos] != kThatWord && ids[pos] != kTopicWord;
    // 1. $WORD
    if (word_here && ids[pos] != kNoWord) {
      if (uint32_t c = edge(node, ids[pos] | kPriorityBit); c != 0 && go(c, pos + 1, out))
        return true;
    }
    // 2. #, zero or more
    if (n.hash != 0 && wild(n.hash, pos, 0, out)) return true;
    // 3. _, one or more
    if (n.under != 0 && word_here && wild(n.under, pos, 1, out)) return true;
    // 4. the exact word, or a <THAT>/<TOPIC> marker
    if (pos < ids.size() && ids[pos] != kNoWord) {
      if (uint32_t c = edge(node, ids[pos]); c != 0 && go(c, pos + 1, out)) return true;
    }
    // 5. <set>: the longest phrase of the set first
    if (word_here) {
      for (uint32_t e = n.set_edges; e != 0; e = bot.set_edges[e - 1].next) {
        const uint32_t set_index = bot.set_edges[e - 1].set, child = bot.set_edges[e - 1].child;
        auto it = bot.sets.find(bot.set_names[set_index]);
        const size_t limit = part_end[pos];
        const bool number = bot.set_names[set_index] == "number";
        if (it == bot.sets.end() && !number) continue;
        if (!number && it->second.first_words.count(words[pos]) == 0) continue;
        const size_t max_words = number ? 1 : it->second.max_words;
        for (size_t len = std::min(max_words, limit - pos); len >= 1; --len) {
          bool member = false;
          if (number) {
            member =
                !words[pos].empty() && std::all_of(words[pos].begin(), words[pos].end(),
                                                   [](char ch) { return ch >= '0' && ch <= '9'; });
          } else {
            member = it->second.phrases.count(text::join(words, pos, len)) > 0;
          }
          if (member) {
            caps.push_back({static_cast<uint32_t>(pos), static_cast<uint32_t>(len)});
            if (go(child, pos + len, out)) return true;
            caps.pop_back();
          }
        }
      }
    }
    // 6. ^, zero or more
    if (n.caret != 0 && wild(n.caret, pos, 0, out)) return true;
    // 7. *, one or more
    if (n.star != 0 && word_here && wild(n.star, pos, 1, out)) return true;
    return false;
  }
};

}  // namespace

Match Bot::Impl::match(const std::vector<std::string>& input, const std::vector<std::string>& that,
                       const std::vector<std::string>& topic, uint64_t learner, size_t max_steps,
                       size_t& steps, bool& too_long) {
  std::vector<std::string> words;
  std::vector<uint32_t> ids;
  std::vector<size_t> part_end;
  auto add_part = [&](const std::vector<std::string>& part, uint32_t marker) {
    const size_t end = words.size() + part.size();
    for (const std::string& w : part) {
      words.push_back(text::upper(w));  // matching is upper case; stars keep the input's spelling
      ids.push_back(wordId(words.back(), false));
      part_end.push_back(end);
    }
    if (marker != kNoWord) {
      words.emplace_back(marker == kThatWord ? "<THAT>" : "<TOPIC>");
      ids.push_back(marker);
      part_end.push_back(end);
    }
  };
  static const std::vector<std::string> kUnknown{"UNKNOWN"};
  words.reserve(input.size() + that.size() + topic.size() + 4);
  ids.reserve(words.capacity());
  part_end.reserve(words.capacity());
  add_part(input, kThatWord);
  add_part(that.empty() ? kUnknown : that, kTopicWord);
  add_part(topic.empty() ? kUnknown : topic, kNoWord);

  Matcher m{*this, ids, words, learner, part_end, {}, 0, max_steps, false};
  Match result;
  int category = -1;
  const bool found = m.go(0, 0, category);
  steps = m.steps;
  too_long = m.too_long;
  if (!found) return result;
  result.category = category;
  const size_t that_start = input.size() + 1;
  const size_t topic_start = that_start + (that.empty() ? 1 : that.size()) + 1;
  const std::string nullstar = properties.count("nullstar") ? properties.at("nullstar") : "";
  for (const Capture& c : m.caps) {
    std::string s;
    const std::vector<std::string>* src = &input;
    size_t base = 0;
    if (c.start >= topic_start) {
      src = topic.empty() ? &kUnknown : &topic;
      base = topic_start;
    } else if (c.start >= that_start) {
      src = that.empty() ? &kUnknown : &that;
      base = that_start;
    }
    s = c.len == 0 ? nullstar : text::join(*src, c.start - base, c.len);
    (src == &input ? result.stars : (c.start >= topic_start ? result.topicstars : result.thatstars))
        .push_back(s);
  }
  return result;
}

}  // namespace toon::dialog
