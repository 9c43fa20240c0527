// SPDX-License-Identifier: GPL-3.0-or-later
#include "args.h"

#include <cstdio>

namespace toon::cli {

Args::Args(std::string program, std::vector<std::string> words)
    : program_(std::move(program)), words_(std::move(words)) {}

std::optional<std::string> Args::shift() {
  for (auto it = words_.begin(); it != words_.end(); ++it) {
    if (it->size() > 1 && (*it)[0] == '-' && *it != "--") continue;
    std::string word = std::move(*it);
    words_.erase(it);
    return word;
  }
  return std::nullopt;
}

bool Args::flag(std::string_view name) {
  for (auto it = words_.begin(); it != words_.end(); ++it) {
    if (*it == name) {
      words_.erase(it);
      return true;
    }
  }
  return false;
}

std::optional<std::string> Args::option(std::string_view name) {
  for (auto it = words_.begin(); it != words_.end(); ++it) {
    if (*it == name) {
      if (it + 1 == words_.end()) {
        errors_.push_back(std::string(name) + " needs a value");
        words_.erase(it);
        return std::nullopt;
      }
      std::string value = std::move(*(it + 1));
      words_.erase(it, it + 2);
      return value;
    }
    if (it->size() > name.size() && it->compare(0, name.size(), name) == 0 &&
        (*it)[name.size()] == '=') {
      std::string value = it->substr(name.size() + 1);
      words_.erase(it);
      return value;
    }
  }
  return std::nullopt;
}

std::vector<std::string> Args::rest() {
  std::vector<std::string> out;
  while (std::optional<std::string> w = shift())
    out.push_back(std::move(*w));
  return out;
}

bool Args::wantsHelp() const {
  for (const std::string& w : words_) {
    if (w == "-h" || w == "--help") return true;
  }
  return false;
}

bool Args::finish() {
  for (const std::string& w : words_) {
    if (w.size() > 1 && w[0] == '-') errors_.push_back("unknown option " + w + " (see --help)");
  }
  for (const std::string& e : errors_)
    std::fprintf(stderr, "%s: %s\n", program_.c_str(), e.c_str());
  return errors_.empty();
}

int usageError(const Args& args, std::string_view message) {
  std::fprintf(stderr, "%s: %.*s\n", args.program().c_str(), static_cast<int>(message.size()),
               message.data());
  return 2;
}

}  // namespace toon::cli

namespace toon::cli {

int runVerb(Args& args, std::initializer_list<Verb> verbs, std::string_view help) {
  std::string names;
  for (const Verb& v : verbs)
    names += (names.empty() ? "" : ", ") + std::string(v.name);
  const std::optional<std::string> verb = args.shift();
  if (!verb) return usageError(args, "needs one of " + names + " (see --help)");
  args.setProgram(args.program() + " " + *verb);
  if (args.wantsHelp()) {
    std::fwrite(help.data(), 1, help.size(), stdout);
    return 0;
  }
  for (const Verb& v : verbs) {
    if (*verb == v.name) return v.run(args);
  }
  return usageError(args, "unknown; expected one of " + names + " (see --help)");
}

std::optional<std::string> outOption(Args& args) {
  std::optional<std::string> out = args.option("-o");
  if (!out) out = args.option("--out");
  return out;
}

}  // namespace toon::cli
