// toonface: the command line of the talking cartoon face engine.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "command.h"
#include "toon/base/temporary.h"
#include "toon/render/offscreen.h"

namespace {

using toon::cli::Command;

std::array<const Command*, 13> allCommands() {
  return {&toon::cli::chatCommand(),   &toon::cli::serveCommand(),   &toon::cli::sayCommand(),
          &toon::cli::voicesCommand(), &toon::cli::playCommand(),    &toon::cli::shotCommand(),
          &toon::cli::sheetCommand(),  &toon::cli::fapCommand(),     &toon::cli::faceCommand(),
          &toon::cli::botCommand(),    &toon::cli::visemesCommand(), &toon::cli::editorCommand(),
          &toon::cli::benchCommand()};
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

constexpr std::string_view kGlobalHelp =
    "\n"
    "options every command takes:\n"
    "  --quiet                 no notices and no progress bar: only results and errors\n"
    "  --progress auto|always|never   the progress bar of long renders (auto: on a terminal)\n"
    "  --json                  info, check and bench print one JSON document instead of text\n"
    "  --                      ends the options: every word after it is an argument\n"
    "  -                       standard input or output where a command reads or writes a file\n"
    "  -V, --version           the version\n"
    "\n"
    "--face F, wherever a command takes it: a glTF face (.glb or .gltf), or a bundled face by\n"
    "its name: pip, olli or bo (toonface face list).\n";

// Takes the options every command shares out of the words (before `--`); false, with a message,
// on a bad value.
bool takeGlobalOptions(std::vector<std::string>& words) {
  toon::cli::GlobalOptions& g = toon::cli::globalOptions();
  std::string progress = "auto";
  for (size_t i = 0; i < words.size() && words[i] != "--";) {
    const std::string& w = words[i];
    const auto at = words.begin() + static_cast<std::ptrdiff_t>(i);
    if (w == "--quiet") {
      g.quiet = true;
    } else if (w == "--json") {
      g.json = true;
    } else if (w == "--progress" || w.starts_with("--progress=")) {
      if (w == "--progress") {
        if (i + 1 >= words.size()) {
          std::fputs("toonface: --progress needs auto, always or never\n", stderr);
          return false;
        }
        progress = words[i + 1];
        words.erase(at + 1);
      } else {
        progress = w.substr(11);
      }
      if (progress != "auto" && progress != "always" && progress != "never") {
        std::fprintf(stderr, "toonface: --progress must be auto, always or never (not '%s')\n",
                     progress.c_str());
        return false;
      }
    } else {
      ++i;
      continue;
    }
    words.erase(words.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (g.quiet && progress == "auto") progress = "never";
  // The progress bar (engine/render) reads it from the environment.
  if (progress == "always") ::setenv("TOON_PROGRESS", "1", 1);
  if (progress == "never") ::setenv("TOON_PROGRESS", "0", 1);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // SIGINT, SIGTERM or SIGHUP during a save removes its temporaries (files, the video's or the
  // frames' folder, ffmpeg with them) and ends the process by the signal; the target stays whole.
  toon::base::installTemporaryCleanup();
  std::vector<std::string> words(argv + 1, argv + argc);
  if (!takeGlobalOptions(words)) return 2;
  if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    printUsage();
    std::fwrite(kGlobalHelp.data(), 1, kGlobalHelp.size(), stdout);
    return 0;
  }
  if (words[0] == "--version" || words[0] == "-V") {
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
    const int status = c->run(args);
    // (say warms the GL driver up while it speaks; a command that ends early must not exit
    // under that thread)
    toon::render::OffscreenContext::waitForWarmUp();
    return status;
  }
  std::fprintf(stderr, "toonface: unknown command '%s'; `toonface --help` lists them\n",
               words[0].c_str());
  return 2;
}
