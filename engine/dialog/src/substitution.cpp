// SPDX-License-Identifier: GPL-3.0-or-later
#include "substitution.h"

#include <algorithm>

#include "text.h"

namespace toon::dialog {
namespace {
unsigned char lowerByte(unsigned char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<unsigned char>(c + 32) : c;
}
// Marks that end a word as a blank does, for rules written " word ".
bool endsWord(unsigned char c) {
  return c == ',' || c == '.' || c == '!' || c == '?' || c == ';' || c == ':' || c == '"' ||
         c == ')';
}
}  // namespace

int Substitutions::child(int node, unsigned char c) const {
  if (node == 0) return root_[c];
  const auto& next = nodes_[static_cast<size_t>(node)].next;
  auto it = std::lower_bound(
      next.begin(), next.end(), c,
      [](const std::pair<unsigned char, int>& p, unsigned char k) { return p.first < k; });
  return it != next.end() && it->first == c ? it->second : 0;
}

void Substitutions::add(std::string_view from, std::string_view to) {
  if (from.empty()) return;
  int node = 0;
  for (char ch : from) {
    const unsigned char c = lowerByte(static_cast<unsigned char>(ch));
    int next = child(node, c);
    if (next == 0) {
      next = static_cast<int>(nodes_.size());
      nodes_.emplace_back();
      if (node == 0) {
        root_[c] = next;
      } else {
        auto& v = nodes_[static_cast<size_t>(node)].next;
        v.insert(std::lower_bound(v.begin(), v.end(), std::make_pair(c, 0)), {c, next});
      }
    }
    node = next;
  }
  Node& leaf = nodes_[static_cast<size_t>(node)];
  if (leaf.rule < 0) {
    leaf.rule = static_cast<int>(to_.size());
    to_.emplace_back(to);
    ends_blank_.push_back(text::isBlank(from.back()));
    ++rules_;
  } else {
    to_[static_cast<size_t>(leaf.rule)] = std::string(to);
  }
}

std::string Substitutions::apply(std::string_view input) const {
  if (rules_ == 0) return std::string(input);
  std::string s;
  s.reserve(input.size() + 2);
  s += ' ';
  s += input;
  s += ' ';
  std::string out;
  out.reserve(s.size() + 16);
  size_t i = 0;
  while (i < s.size()) {
    int node = 0;
    int best_rule = -1;
    size_t best_len = 0;
    bool best_before_mark = false;
    for (size_t k = i; k < s.size(); ++k) {
      const unsigned char c = lowerByte(static_cast<unsigned char>(s[k]));
      if (k > i && endsWord(c)) {
        // A rule ending in a blank ends before a mark too: "colour?" is " colour " and a "?".
        const int blank = child(node, ' ');
        if (blank != 0 && nodes_[static_cast<size_t>(blank)].rule >= 0) {
          best_rule = nodes_[static_cast<size_t>(blank)].rule;
          best_len = k - i;
          best_before_mark = true;
        }
      }
      node = child(node, c);
      if (node == 0) break;
      if (nodes_[static_cast<size_t>(node)].rule >= 0) {
        best_rule = nodes_[static_cast<size_t>(node)].rule;
        best_len = k - i + 1;
        best_before_mark = false;
      }
    }
    if (best_rule < 0) {
      out += s[i++];
      continue;
    }
    const std::string& to = to_[static_cast<size_t>(best_rule)];
    if (best_before_mark) {
      std::string_view emit(to);
      if (!emit.empty() && text::isBlank(emit.back())) emit.remove_suffix(1);
      out += emit;
      i += best_len;  // the mark is the next character
    } else if (ends_blank_[static_cast<size_t>(best_rule)] && best_len > 1) {
      // Leave the rule's trailing blank in the text for the next rule to start on.
      std::string_view emit(to);
      if (!emit.empty() && text::isBlank(emit.back())) emit.remove_suffix(1);
      out += emit;
      i += best_len - 1;
    } else {
      out += to;
      i += best_len;
    }
  }
  return text::collapse(out);
}

}  // namespace toon::dialog
