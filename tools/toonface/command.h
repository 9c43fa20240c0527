// The toonface subcommands: each lives in its own cmd_*.cpp and is listed in main.cpp.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string_view>

#include "args.h"

namespace toon::cli {

struct Command {
  std::string_view name;     // "fap"
  std::string_view summary;  // one line for `toonface --help`
  std::string_view help;     // the whole text for `toonface NAME --help`
  int (*run)(Args& args);    // exit status: 0 ok, 1 the work failed, 2 bad usage
};

const Command& fapCommand();
const Command& benchCommand();
const Command& faceCommand();
const Command& botCommand();
const Command& shotCommand();
const Command& sheetCommand();
const Command& playCommand();
const Command& visemesCommand();
const Command& editorCommand();
const Command& chatCommand();
const Command& sayCommand();
const Command& voicesCommand();
const Command& serveCommand();

}  // namespace toon::cli
