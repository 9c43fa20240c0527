// toon::dialog::Bot, an AIML 1.0.1 / 2.0 interpreter: loads a bot's AIML and side files, and
// answers a session's input with text and, from <oob><emotion>, a mood for the face.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <ctime>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "toon/base/result.h"

namespace toon::dialog {

// Bounds that keep any AIML (and any user) from hanging, crashing or flooding the face; hitting
// one gives a notice (answering) or a LoadProblem (loading), never a hang.
struct Limits {
  int srai_depth = 48;          // nested <srai>
  int srai_per_reply = 512;     // <srai> evaluations answering one input
  int loop_iterations = 100;    // passes of a <condition> with <loop/>
  size_t input_bytes = 2000;    // longer input is cut
  size_t reply_bytes = 4000;    // longer replies are cut
  size_t history = 16;          // inputs and replies kept for <that>, <input>, …
  size_t match_steps = 200000;  // graph steps for one match (pathological patterns)
  // Work answering one input, all sentences and <srai> together: past any of these the reply
  // stops where it is (the text so far) with a notice.
  size_t reply_match_steps = 2000000;  // graph steps of all its matches
  size_t eval_steps = 200000;          // template elements evaluated
  int reply_ms = 1000;                 // wall-clock milliseconds
  int eval_depth = 512;        // elements nested while evaluating, through every <srai> (the stack)
  size_t value_bytes = 65536;  // any text built answering: a variable, a star, an <srai>, a reply
  size_t predicates = 1000;    // predicates one session may hold; new ones past it are not set
  size_t learned_per_session = 500;  // categories one session may <learn>; the oldest is dropped
  size_t learned_nodes = 1000000;    // graph nodes learning may add to a bot, all sessions
  size_t learnf_bytes = 1000000;     // learnf.aiml stops growing here
  // Loading.
  int template_depth = 64;            // nested elements in a template (ALICE, Rosie: ≤ 12)
  size_t file_bytes = 16u << 20;      // one AIML or side file (ALICE's largest: 0.8 MB)
  size_t bot_bytes = 256u << 20;      // all the files of one load
  size_t substitution_rules = 20000;  // rules of one table (normal, person, …); the rest skipped
  size_t substitution_bytes = 256;    // one rule's "from" or "to"; a longer rule is skipped
};

struct Options {
  Limits limits;
  // <learnf> writes its categories into this folder (learnf.aiml) and nowhere else; empty: refused.
  std::string learnf_folder;
  // Seed of the <random> choices; 0 draws one from the system.
  uint32_t seed = 0;
  // The time <date> and <interval> read; unset: the clock.
  std::optional<std::time_t> now;
};

// A problem met while loading: a base::Error (the file, its 1-based line where known, what is
// wrong; text() is "file:line: message") that may be only a warning.
struct LoadProblem : base::Error {
  LoadProblem() = default;
  LoadProblem(std::string in_file, int at_line, std::string what, bool is_warning = false)
      : base::Error{std::move(in_file), at_line, 0, std::move(what)}, warning(is_warning) {}
  // A warning: one category skipped or unable to match, all else loaded (bot --check exits 0 on
  // warnings alone); an error loses a whole file or more.
  bool warning = false;
};

struct LoadReport {
  size_t files = 0;
  size_t categories = 0;  // categories added
  size_t duplicates = 0;  // categories that replaced an earlier one with the same path
  std::vector<std::string> duplicate_paths;  // "PATTERN <THAT> THAT <TOPIC> TOPIC (file:line)"
  std::vector<LoadProblem> problems;
};

// A mood carried by <oob><emotion intensity="0.7">joy</emotion></oob>.
struct Mood {
  std::string emotion;     // lower case: joy, sadness, anger, fear, disgust, surprise, …
  float intensity = 1.0f;  // 0..1
};

struct Reply {
  std::string text;                  // what the face says: oob removed, spaces collapsed
  std::optional<Mood> mood;          // the last mood the templates gave
  std::vector<std::string> notices;  // limits hit, refused elements (each once per bot)
};

// One user's conversation: predicates and history.
struct Session {
  std::map<std::string, std::string> predicates;         // <set name>/<get name>, keys lower case
  std::deque<std::string> requests;                      // whole inputs, newest first
  std::deque<std::string> inputs;                        // input sentences, newest first
  std::deque<std::string> responses;                     // whole replies, newest first
  std::deque<std::vector<std::string>> reply_sentences;  // the replies' sentences, newest first
  std::string id = "toonface-user";
  // The categories this session taught with <learn>, oldest first, as the bot numbers them.
  std::deque<uint64_t> learned;
  // Who this session is to what it <learn>s (AIML 2.0: <learn> teaches the bot for this client;
  // <learnf> for all): its learned categories match its own input only. 0 until it learns.
  uint64_t learner = 0;
};

class Bot {
 public:
  explicit Bot(Options options = {});
  ~Bot();
  Bot(Bot&&) noexcept;
  Bot& operator=(Bot&&) noexcept;

  // Loads a bot folder (aiml/, sets/, maps/, substitutions/, system/ or Program AB's
  // aiml/ sets/ maps/ config/, or *.aiml anywhere below it) or one .aiml file. AIML files load
  // in name order, later categories replacing earlier ones with the same path. A malformed file
  // is reported with file:line and the rest still loads.
  LoadReport load(const std::string& path);

  // Loads AIML held in memory; `name` names it in problems.
  LoadReport loadText(std::string_view aiml, const std::string& name);

  // Answers one input line: normalised, split into sentences, each matched and answered in turn.
  Reply respond(Session& session, std::string_view input);

  // Forgets what `session` taught the bot (a conversation that ends: serve's sessions share one
  // bot, and what a closed one learned would otherwise stay in its graph for good).
  void forgetSession(Session& session);

  // What loading alone does not find, as warnings at file:line: a category that <srai>s to
  // itself or through a cycle (stars standing for any words), a pattern that normalised input can
  // never meet ("WHATS UP" where "whats" becomes "what is"), a template that says the user's
  // words (<star/> of a wildcard) without <person>. For `bot --check`; costs one match per <srai>.
  std::vector<LoadProblem> check() const;

  size_t categoryCount() const;
  // A bot property (<bot name>), or nullopt.
  std::optional<std::string> property(const std::string& name) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace toon::dialog
