// Substitution tables (normal, denormal, person, person2, gender): one pass, longest rule first,
// matched without regard to ASCII case (private).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace toon::dialog {

class Substitutions {
 public:
  // Adds a rule; a later rule with the same `from` replaces the earlier one.
  void add(std::string_view from, std::string_view to);
  size_t size() const { return rules_; }

  // Applies the rules to " text ", in one pass from left to right: at each position the longest
  // rule that matches is replaced, and the text it produced is not matched again. A rule's
  // trailing blank is left for the next rule to start on, so " i am " and " you " both apply in
  // "i am you". A rule ending in a blank also ends before , . ! ? ; : " ) ("colour?" meets
  // " colour "), the mark kept. Returns the result without the padding blanks.
  std::string apply(std::string_view text) const;

 private:
  struct Node {
    std::vector<std::pair<unsigned char, int>> next;  // sorted by byte
    int rule = -1;                                    // index into to_, where a rule ends here
  };
  int child(int node, unsigned char c) const;

  std::vector<Node> nodes_{1};
  std::array<int, 256> root_{};  // children of the root, 0 = none
  std::vector<std::string> to_;
  std::vector<bool> ends_blank_;
  size_t rules_ = 0;
};

}  // namespace toon::dialog
