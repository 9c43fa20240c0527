// toonface bot: a text-only chat with an AIML bot, and a check of a bot folder.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <iostream>
#include <string>

#include "command.h"
#include "data_dir.h"
#include "json.h"
#include "toon/app/chat.h"
#include "toon/dialog/bot.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface bot [--bot DIR] [--seed N] [--learnf DIR]\n"
    "                                        chat on stdin/stdout: one reply line per input line;\n"
    "                                        the mood, when a reply has one, as [mood: joy 0.8]\n"
    "                                        on stderr (the bundled bot when no --bot); <learnf>\n"
    "                                        keeps what it learns in DIR/learnf.aiml (else it is\n"
    "                                        refused), loaded again at the next start\n"
    "  toonface bot --check DIR|FILE...       load bots and report files, categories, duplicate\n"
    "                                        paths, errors and warnings (file:line); exit 1 on\n"
    "                                        errors (a file lost), 0 on warnings alone (a\n"
    "                                        category skipped); --duplicates lists the paths\n";

int check(const std::vector<std::string>& paths, bool verbose) {
  int failed = 0;
  const bool json = globalOptions().json;
  if (json) std::printf("[");
  for (size_t i = 0; i < paths.size(); ++i) {
    const std::string& path = paths[i];
    dialog::Bot bot;
    const dialog::LoadReport r = bot.load(path);
    size_t errors = 0;
    for (const dialog::LoadProblem& p : r.problems)
      errors += p.warning ? 0 : 1;
    failed += errors > 0 ? 1 : 0;
    if (json) {
      std::printf(
          "%s\n {\"bot\": %s, \"files\": %zu, \"categories\": %zu, \"in_graph\": %zu, "
          "\"duplicates\": %zu, \"errors\": %zu, \"warnings\": %zu, \"problems\": [",
          i == 0 ? "" : ",", jsonString(path).c_str(), r.files, r.categories, bot.categoryCount(),
          r.duplicates, errors, r.problems.size() - errors);
      const char* sep = "";
      for (const dialog::LoadProblem& p : r.problems) {
        std::printf("%s\n  {\"file\": %s, \"line\": %d, \"warning\": %s, \"message\": %s}", sep,
                    jsonString(p.file).c_str(), p.line, p.warning ? "true" : "false",
                    jsonString(p.message).c_str());
        sep = ",";
      }
      std::printf("]}");
      continue;
    }
    std::printf(
        "%s: %zu files, %zu categories (%zu in the graph), %zu duplicate paths, %zu errors, %zu "
        "warnings\n",
        path.c_str(), r.files, r.categories, bot.categoryCount(), r.duplicates, errors,
        r.problems.size() - errors);
    for (const dialog::LoadProblem& p : r.problems)
      std::printf("  %s%s\n", p.warning ? "warning: " : "", p.text().c_str());
    if (verbose) {
      for (const std::string& d : r.duplicate_paths)
        std::printf("  duplicate: %s\n", d.c_str());
    }
  }
  if (json) std::printf("\n]\n");
  return failed > 0 ? 1 : 0;
}

int run(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kHelp.data(), 1, kHelp.size(), stdout);
    return 0;
  }
  const bool checking = args.flag("--check");
  const bool verbose = args.flag("--duplicates");
  const std::optional<std::string> dir = args.option("--bot");
  const std::optional<std::string> learnf = args.option("--learnf");
  const std::optional<int64_t> seed = args.integer("--seed", 0, UINT32_MAX, 0);
  std::vector<std::string> rest = args.rest();
  if (!args.finish()) return 2;
  if (checking) {
    if (dir) rest.push_back(*dir);
    if (rest.empty()) rest.push_back(bundledBotPath());
    return check(rest, verbose);
  }
  if (!rest.empty()) return usageError(args, "unexpected " + rest[0] + " (see --help)");
  dialog::Options options;
  options.seed = static_cast<uint32_t>(*seed);
  options.learnf_folder = learnf.value_or("");
  dialog::Bot bot(options);
  const std::string path = dir.value_or(bundledBotPath());
  const dialog::LoadReport r = bot.load(path);
  for (const dialog::LoadProblem& p : r.problems)
    std::fprintf(stderr, "%s\n", p.text().c_str());
  if (bot.categoryCount() == 0) {
    std::fprintf(stderr, "%s: no categories loaded; nothing to chat with\n", path.c_str());
    return 1;
  }
  dialog::Session session;
  std::string line;
  while (std::getline(std::cin, line)) {
    const dialog::Reply reply = bot.respond(session, line);
    for (const std::string& n : reply.notices)
      std::fprintf(stderr, "notice: %s\n", n.c_str());
    if (reply.mood)
      std::fprintf(stderr, "[mood: %s %.2f]\n", reply.mood->emotion.c_str(),
                   static_cast<double>(reply.mood->intensity));
    std::printf("%s\n", app::printable(reply.text).c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

const Command& botCommand() {
  static const Command c{"bot", "chat with the AIML bot as text; check a bot's files", kHelp, run};
  return c;
}

}  // namespace toon::cli
