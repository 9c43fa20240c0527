// A small argument reader for the subcommands: positionals, --flags and --options with values.
// `--` ends the options (every word after it is positional); a lone `-` is a positional (standard
// input or output where a command reads or writes a file).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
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
  // True (and removes it) where --name appears before `--`.
  bool flag(std::string_view name);
  // Removes --name VALUE or --name=VALUE (before `--`) and returns VALUE; records an error where
  // VALUE is missing.
  std::optional<std::string> option(std::string_view name);
  // --name as a finite number in [lo, hi]: `fallback` where absent; nullopt, with an error
  // recorded, where it is not a number (nan and inf included) or out of range — so once finish()
  // returned true, every number() and integer() taken before it holds a value.
  std::optional<double> number(std::string_view name, double lo, double hi, double fallback);
  // --name as a whole number in [lo, hi], the same way.
  std::optional<int64_t> integer(std::string_view name, int64_t lo, int64_t hi, int64_t fallback);
  // The remaining positional words.
  std::vector<std::string> rest();
  // True where -h or --help appears before `--`.
  bool wantsHelp() const;

  // After all options and positionals were taken: prints "PROGRAM: unknown option --x (see
  // --help)" for anything left that starts with '-', "unexpected word" for positionals nobody
  // took, and any recorded error, to stderr; true when all is well.
  bool finish();

 private:
  // The words before `--` (where options may be).
  size_t optionEnd() const;

  std::string program_;
  std::vector<std::string> words_;
  std::vector<std::string> errors_;
};

// Takes the output path, given as -o PATH or --out PATH.
std::optional<std::string> outOption(Args& args);

// Prints "PROGRAM: message" to stderr and returns 2, the exit status for bad usage.
int usageError(const Args& args, std::string_view message);

// The options every command takes, set once by main: --quiet (no notices or progress, only
// results and errors) and --json (info, check and bench print one JSON document).
struct GlobalOptions {
  bool quiet = false;
  bool json = false;
};
GlobalOptions& globalOptions();

// Prints "PROGRAM: message" to stderr unless --quiet: a notice, not an error.
void notice(const Args& args, std::string_view message);

// A sub-verb of a command ("fap info").
struct Verb {
  std::string_view name;
  int (*run)(Args& args);
};

// Takes the verb from the arguments and runs it; --help after it prints `help`; a missing or
// unknown verb is a usage error listing the verbs.
int runVerb(Args& args, std::initializer_list<Verb> verbs, std::string_view help);

}  // namespace toon::cli
