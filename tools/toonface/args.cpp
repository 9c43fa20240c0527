// SPDX-License-Identifier: GPL-3.0-or-later
#include "args.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace toon::cli {

Args::Args(std::string program, std::vector<std::string> words)
    : program_(std::move(program)), words_(std::move(words)) {}

size_t Args::optionEnd() const {
  for (size_t i = 0; i < words_.size(); ++i) {
    if (words_[i] == "--") return i;
  }
  return words_.size();
}

std::optional<std::string> Args::shift() {
  const size_t end = optionEnd();
  for (size_t i = 0; i < words_.size(); ++i) {
    if (i == end) continue;  // the `--` itself
    const std::string& w = words_[i];
    if (i < end && w.size() > 1 && w[0] == '-') continue;
    std::string word = std::move(words_[i]);
    words_.erase(words_.begin() + static_cast<std::ptrdiff_t>(i));
    return word;
  }
  return std::nullopt;
}

bool Args::flag(std::string_view name) {
  const size_t end = optionEnd();
  for (size_t i = 0; i < end; ++i) {
    if (words_[i] == name) {
      words_.erase(words_.begin() + static_cast<std::ptrdiff_t>(i));
      return true;
    }
  }
  return false;
}

std::optional<std::string> Args::option(std::string_view name) {
  const size_t end = optionEnd();
  for (size_t i = 0; i < end; ++i) {
    const std::string& w = words_[i];
    const auto at = words_.begin() + static_cast<std::ptrdiff_t>(i);
    if (w == name) {
      if (i + 1 >= end) {
        errors_.push_back(std::string(name) + " needs a value");
        words_.erase(at);
        return std::nullopt;
      }
      std::string value = std::move(words_[i + 1]);
      words_.erase(at, at + 2);
      return value;
    }
    if (w.size() > name.size() && w.compare(0, name.size(), name) == 0 && w[name.size()] == '=') {
      std::string value = w.substr(name.size() + 1);
      words_.erase(at);
      return value;
    }
  }
  return std::nullopt;
}

namespace {

std::string rangeText(double lo, double hi) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g..%g", lo, hi);
  return buf;
}

}  // namespace

std::optional<double> Args::number(std::string_view name, double lo, double hi, double fallback) {
  const std::optional<std::string> text = option(name);
  if (!text) return fallback;
  char* end = nullptr;
  const double v = std::strtod(text->c_str(), &end);
  if (text->empty() || end != text->c_str() + text->size() || !std::isfinite(v) || v < lo ||
      v > hi) {
    errors_.push_back(std::string(name) + " must be a number in " + rangeText(lo, hi) + " (not '" +
                      *text + "')");
    return std::nullopt;
  }
  return v;
}

std::optional<int64_t> Args::integer(std::string_view name, int64_t lo, int64_t hi,
                                     int64_t fallback) {
  const std::optional<std::string> text = option(name);
  if (!text) return fallback;
  int64_t v = 0;
  const char* first = text->data();
  const char* last = first + text->size();
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (text->empty() || ec != std::errc{} || ptr != last || v < lo || v > hi) {
    errors_.push_back(std::string(name) + " must be a whole number in " +
                      rangeText(static_cast<double>(lo), static_cast<double>(hi)) + " (not '" +
                      *text + "')");
    return std::nullopt;
  }
  return v;
}

std::vector<std::string> Args::rest() {
  std::vector<std::string> out;
  while (std::optional<std::string> w = shift())
    out.push_back(std::move(*w));
  return out;
}

bool Args::wantsHelp() const {
  const size_t end = optionEnd();
  for (size_t i = 0; i < end; ++i) {
    if (words_[i] == "-h" || words_[i] == "--help") return true;
  }
  return false;
}

bool Args::finish() {
  const size_t end = optionEnd();
  for (size_t i = 0; i < words_.size(); ++i) {
    const std::string& w = words_[i];
    if (i == end) continue;
    if (i < end && w.size() > 1 && w[0] == '-') {
      errors_.push_back("unknown option " + w + " (see --help)");
    } else {
      errors_.push_back("unexpected word '" + w +
                        "' (a text with spaces goes in quotes: \"like this\"; see --help)");
    }
  }
  words_.clear();
  for (const std::string& e : errors_)
    std::fprintf(stderr, "%s: %s\n", program_.c_str(), e.c_str());
  const bool ok = errors_.empty();
  errors_.clear();
  return ok;
}

int usageError(const Args& args, std::string_view message) {
  std::fprintf(stderr, "%s: %.*s\n", args.program().c_str(), static_cast<int>(message.size()),
               message.data());
  return 2;
}

GlobalOptions& globalOptions() {
  static GlobalOptions options;
  return options;
}

void notice(const Args& args, std::string_view message) {
  if (globalOptions().quiet) return;
  std::fprintf(stderr, "%s: %.*s\n", args.program().c_str(), static_cast<int>(message.size()),
               message.data());
}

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
