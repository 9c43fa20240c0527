// toonface: the command line of the talking cartoon face engine.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "command.h"

namespace {

using toon::cli::Command;

std::array<const Command*, 12> allCommands() {
  return {&toon::cli::chatCommand(),    &toon::cli::sayCommand(),    &toon::cli::voicesCommand(),
          &toon::cli::playCommand(),    &toon::cli::shotCommand(),   &toon::cli::sheetCommand(),
          &toon::cli::fapCommand(),     &toon::cli::faceCommand(),   &toon::cli::botCommand(),
          &toon::cli::visemesCommand(), &toon::cli::editorCommand(), &toon::cli::benchCommand()};
}

void printUsage() {
  std::fputs(
      "toonface — talking cartoon faces driven by MPEG-4 facial animation parameters\n"
      "\n"
      "usage: toonface COMMAND [ARGS...]    (toonface COMMAND --help shows a command's options)\n"
      "\n"
      "commands:\n",
      stdout);
  for (const Command* c : allCommands()) {
    std::printf("  %-8.*s %.*s\n", static_cast<int>(c->name.size()), c->name.data(),
                static_cast<int>(c->summary.size()), c->summary.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    printUsage();
    return 0;
  }
  if (words[0] == "--version") {
    std::puts("toonface 0.1.0");
    return 0;
  }
  for (const Command* c : allCommands()) {
    if (words[0] != c->name) continue;
    if (words.size() == 2 && (words[1] == "--help" || words[1] == "-h")) {
      std::fwrite(c->help.data(), 1, c->help.size(), stdout);
      return 0;
    }
    toon::cli::Args args("toonface " + words[0],
                         std::vector<std::string>(words.begin() + 1, words.end()));
    return c->run(args);
  }
  std::fprintf(stderr, "toonface: unknown command '%s'; `toonface --help` lists them\n",
               words[0].c_str());
  return 2;
}
