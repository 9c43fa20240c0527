// toonface bot: a text-only chat with an AIML bot, and a check of a bot folder.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <iostream>
#include <string>

#include "command.h"
#include "data_dir.h"
#include "toon/base/json_string.h"
#include "toon/base/line_input.h"
#include "toon/dialog/bot.h"
#include "toon/dialog/llm_responder.h"
#include "toon/talk/input.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface bot [--bot DIR] [--seed N] [--learnf DIR] [--responder URL [--model NAME]]\n"
    "                                        chat on stdin/stdout: one reply line per input line;\n"
    "                                        the mood, when a reply has one, as [mood: joy 0.8]\n"
    "                                        on stderr (the bundled bot when no --bot); <learnf>\n"
    "                                        keeps what it learns in DIR/learnf.aiml (else it is\n"
    "                                        refused), loaded again at the next start;\n"
    "                                        --responder http://HOST:PORT: a chat-completions\n"
    "                                        endpoint answers, streamed (each sentence printed\n"
    "                                        as it comes), the bot where it cannot (see chat)\n"
    "  toonface bot --check DIR|FILE...       load bots and report files, categories, duplicate\n"
    "                                        paths, errors and warnings (file:line); exit 1 on\n"
    "                                        errors (a file lost), 0 on warnings alone (a\n"
    "                                        category skipped, an <srai> to itself or in a\n"
    "                                        cycle, a pattern normalised input never meets, an\n"
    "                                        echo of the user without <person>); --duplicates\n"
    "                                        lists the paths\n";

int check(const std::vector<std::string>& paths, bool verbose) {
  int failed = 0;
  const bool json = globalOptions().json;
  if (json) std::printf("[");
  for (size_t i = 0; i < paths.size(); ++i) {
    const std::string& path = paths[i];
    dialog::Bot bot;
    dialog::LoadReport r = bot.load(path);
    // What loading alone does not see: srai cycles, patterns input never meets, bare echoes.
    for (dialog::LoadProblem& p : bot.check())
      r.problems.push_back(std::move(p));
    size_t errors = 0;
    for (const dialog::LoadProblem& p : r.problems)
      errors += p.warning ? 0 : 1;
    failed += errors > 0 ? 1 : 0;
    if (json) {
      std::printf(
          "%s\n {\"bot\": %s, \"files\": %zu, \"categories\": %zu, \"in_graph\": %zu, "
          "\"duplicates\": %zu, \"errors\": %zu, \"warnings\": %zu, \"problems\": [",
          i == 0 ? "" : ",", base::jsonString(path).c_str(), r.files, r.categories,
          bot.categoryCount(), r.duplicates, errors, r.problems.size() - errors);
      const char* sep = "";
      for (const dialog::LoadProblem& p : r.problems) {
        std::printf("%s\n  {\"file\": %s, \"line\": %d, \"warning\": %s, \"message\": %s}", sep,
                    base::jsonString(p.file).c_str(), p.line, p.warning ? "true" : "false",
                    base::jsonString(p.message).c_str());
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
  const std::optional<std::string> url = args.option("--responder");
  const std::optional<std::string> model = args.option("--model");
  const std::optional<int64_t> seed = args.integer("--seed", 0, UINT32_MAX, 0);
  std::vector<std::string> rest = args.rest();
  if (!args.finish()) return 2;
  if (model && !url) return usageError(args, "--model goes with --responder");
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
  std::unique_ptr<dialog::Responder> responder =
      std::make_unique<dialog::AimlResponder>(std::move(bot));
  if (url) {
    dialog::LlmOptions llm;
    llm.url = *url;
    llm.model = model.value_or(llm.model);
    auto llm_responder = dialog::LlmResponder::create(std::move(llm), std::move(responder));
    if (!llm_responder) {
      std::fprintf(stderr, "%s\n", llm_responder.error().text().c_str());
      return 1;
    }
    responder = std::move(llm_responder.value());
  }
  const auto printMood = [](const std::optional<dialog::Mood>& mood) {
    if (mood)
      std::fprintf(stderr, "[mood: %s %.2f]\n", mood->emotion.c_str(),
                   static_cast<double>(mood->intensity));
  };
  // (one endless line is cut here; the bot cuts its input again at its own limit)
  std::string line;
  while (base::readLineBounded(std::cin, line, 64 * 1024) != base::LineRead::end) {
    if (!url) {
      const dialog::Reply reply = responder->reply(line);
      for (const std::string& n : reply.notices)
        std::fprintf(stderr, "notice: %s\n", n.c_str());
      printMood(reply.mood);
      std::printf("%s\n", talk::printable(reply.text).c_str());
      std::fflush(stdout);
      continue;
    }
    // Streamed: the mood, then each sentence the moment it is complete, on one line.
    bool first = true;
    const dialog::Reply reply = responder->reply(
        line, [&](std::string_view sentence, const std::optional<dialog::Mood>& m) {
          if (first) {
            printMood(m);
            std::fflush(stderr);
          }
          std::printf("%s%s", first ? "" : " ", talk::printable(sentence).c_str());
          std::fflush(stdout);
          first = false;
        });
    std::printf("\n");
    std::fflush(stdout);
    for (const std::string& n : reply.notices)
      std::fprintf(stderr, "notice: %s\n", n.c_str());
  }
  return 0;
}

}  // namespace

const Command& botCommand() {
  static const Command c{"bot", "chat with the AIML bot as text; check a bot's files", kHelp, run};
  return c;
}

}  // namespace toon::cli
