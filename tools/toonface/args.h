// A small argument reader for the subcommands: positionals, --flags and --options with values.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace toon::cli {

class Args {
 public:
  // `program` is the command prefix used in messages ("toonface fap info").
  Args(std::string program, std::vector<std::string> words);

  const std::string& program() const { return program_; }
  void setProgram(std::string program) { program_ = std::move(program); }

  // Removes and returns the next positional word, or nullopt.
  std::optional<std::string> shift();
  // True (and removes it) where --name appears.
  bool flag(std::string_view name);
  // Removes --name VALUE or --name=VALUE and returns VALUE; records an error where VALUE is
  // missing.
  std::optional<std::string> option(std::string_view name);
  // The remaining positional words.
  std::vector<std::string> rest();
  // True where -h or --help appears anywhere.
  bool wantsHelp() const;

  // After all options were taken: prints "PROGRAM: unknown option --x (see --help)" for anything
  // left that starts with '-', and any recorded error, to stderr; true when all is well.
  bool finish();

 private:
  std::string program_;
  std::vector<std::string> words_;
  std::vector<std::string> errors_;
};

// Takes the output path, given as -o PATH or --out PATH.
std::optional<std::string> outOption(Args& args);

// Prints "PROGRAM: message" to stderr and returns 2, the exit status for bad usage.
int usageError(const Args& args, std::string_view message);

// A sub-verb of a command ("fap info").
struct Verb {
  std::string_view name;
  int (*run)(Args& args);
};

// Takes the verb from the arguments and runs it; --help after it prints `help`; a missing or
// unknown verb is a usage error listing the verbs.
int runVerb(Args& args, std::initializer_list<Verb> verbs, std::string_view help);

}  // namespace toon::cli
