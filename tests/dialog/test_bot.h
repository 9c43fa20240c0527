// A bot made of a few categories and side files in a fresh folder, for the dialog tests.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "toon/dialog/bot.h"

namespace toon::dialog::testing {
namespace fs = std::filesystem;

// A bot made of the given categories (and side files), in a fresh folder.
struct TestBot {
  fs::path dir;
  Bot bot;
  Session session;
  LoadReport report;

  explicit TestBot(const std::string& categories,
                   std::initializer_list<std::pair<std::string, std::string>> files = {},
                   Options options = {})
      : bot([&] {
          options.seed = options.seed == 0 ? 7 : options.seed;
          options.now = options.now.value_or(1767225600);  // 2026-01-01 00:00 UTC
          return options;
        }()) {
    static int counter = 0;
    dir = fs::temp_directory_path() /
          ("toonface-aiml-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(dir);
    for (const auto& [name, content] : files) {
      fs::create_directories((dir / name).parent_path());
      std::ofstream(dir / name) << content;
    }
    std::ofstream(dir / "test.aiml")
        << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<aiml version=\"2.0\">\n"
        << categories << "\n</aiml>\n";
    report = bot.load(dir.string());
  }
  ~TestBot() { fs::remove_all(dir); }
  std::string say(const std::string& input) { return bot.respond(session, input).text; }
};

// One category, on one line.
inline std::string cat(const std::string& pattern, const std::string& tmpl,
                       const std::string& that = "") {
  return "<category><pattern>" + pattern + "</pattern>" +
         (that.empty() ? "" : "<that>" + that + "</that>") + "<template>" + tmpl +
         "</template></category>\n";
}

}  // namespace toon::dialog::testing
