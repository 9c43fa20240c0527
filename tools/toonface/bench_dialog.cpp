// toonface bench dialog: AIML load speed for the bundled bot, Rosie and ALICE, and reply times.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench.h"
#include "data_dir.h"
#include "toon/base/bounded_file.h"
#include "toon/dialog/bot.h"
#include "toon/dialog/conversation_set.h"

namespace toon::cli {
namespace {

long residentKb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return resident * 4;
}

// A few hundred inputs: greetings, questions, statements, junk, in a fixed order.
std::vector<std::string> mixedInputs() {
  const char* openers[] = {"hello",
                           "hi there",
                           "good morning",
                           "how are you",
                           "what is your name",
                           "who made you",
                           "tell me a joke",
                           "what time is it",
                           "I like pizza",
                           "my name is Sam",
                           "what is my name",
                           "do you like music",
                           "I feel happy",
                           "I am sad today",
                           "what can you do",
                           "are you a robot",
                           "where do you live",
                           "thank you",
                           "bye",
                           "what is the meaning of life"};
  const char* tails[] = {"",
                         " please",
                         "?",
                         "!",
                         ". and you?",
                         " today",
                         ". I'm curious.",
                         " lol",
                         ". what do you think?",
                         ", friend",
                         ". It's raining here.",
                         " :)",
                         "... really?",
                         ". Why?",
                         " again"};
  std::vector<std::string> out;
  for (const char* t : tails) {
    for (const char* o : openers)
      out.push_back(std::string(o) + t);
  }
  out.push_back("asdf qwer zxcv");
  out.push_back("\xff\xfe junk \x01");
  out.push_back(std::string(500, 'x'));
  return out;
}

// How bad a reply is, for the worst exchanges: a default, then empty, an echo, a miss.
int badness(const std::string& why) {
  if (why == "a default reply") return 0;
  if (why == "empty") return 1;
  if (why.rfind("echoes", 0) == 0) return 2;
  return 3;
}

// The bundled bot over the first-conversation sets in `dir`: the share of acceptable replies
// (seeds 1 to 3 together), the part written for and the held-out part apart, and the 20 worst
// exchanges of seed 1.
int conversationShares(BenchReport& table, const std::string& dir) {
  std::vector<dialog::ConversationSet> sets;
  for (const char* name : {"first_conversations.txt", "first_conversations_heldout.txt"}) {
    const std::string path = dir + "/" + name;
    if (!std::filesystem::exists(path)) {
      table.line("  conversations: (not found: %s)\n", path.c_str());
      continue;
    }
    auto text = base::readFileBounded(path, 4u << 20);
    if (!text) {
      std::fprintf(stderr, "%s\n", text.error().text().c_str());
      return 1;
    }
    auto set = dialog::parseConversationSet(text.value(), path);
    if (!set) {
      std::fprintf(stderr, "%s\n", set.error().text().c_str());
      return 1;
    }
    sets.push_back(std::move(set.value()));
  }
  if (sets.empty()) return 0;
  table.line("  first conversations, the bundled bot (seeds 1-3): acceptable replies\n");
  struct Worst {
    std::string file;
    dialog::ConversationExchange exchange;
  };
  std::vector<Worst> worst;
  for (const dialog::ConversationSet& set : sets) {
    size_t lines = 0, good = 0;
    for (uint32_t seed : {1u, 2u, 3u}) {
      dialog::Options options;
      options.seed = seed;
      dialog::Bot bot(options);
      bot.load(bundledBotPath());
      dialog::ConversationScore score = dialog::scoreConversations(bot, set);
      lines += score.lines;
      good += score.acceptable;
      if (seed == 1) {
        for (const dialog::ConversationExchange& e : score.exchanges)
          if (!e.why.empty())
            worst.push_back({std::filesystem::path(set.file).filename().string(), e});
      }
    }
    const char* part = set.held_out ? "held-out" : "written for";
    const double share = lines == 0 ? 0.0 : 100.0 * static_cast<double>(good) / lines;
    table.figure(figureKey(std::string("conversation ") + part + " acceptable pct"), share);
    table.line("  %-15s %5zu lines  %5.1f %% acceptable\n", part, set.lineCount(), share);
  }
  std::stable_sort(worst.begin(), worst.end(), [](const auto& a, const auto& b) {
    return badness(a.exchange.why) < badness(b.exchange.why);
  });
  table.line("  the %zu worst exchanges (seed 1):\n", std::min<size_t>(worst.size(), 20));
  for (size_t i = 0; i < worst.size() && i < 20; ++i) {
    const dialog::ConversationExchange& e = worst[i].exchange;
    table.line("    %s:%d: %s\n      => %s  [%s]\n", worst[i].file.c_str(), e.line->line,
               e.line->input.c_str(), e.reply.c_str(), e.why.c_str());
  }
  return 0;
}

}  // namespace

int benchDialog(Args& args) {
  const std::string shared = dataDir() + "/../shared/corpora/aiml";
  const std::optional<std::string> rosie_opt = args.option("--rosie");
  const std::optional<std::string> alice_opt = args.option("--alice");
  const std::optional<std::string> talk_opt = args.option("--conversations");
  if (!args.finish()) return 2;
  struct Set {
    std::string name, path;
  };
  std::vector<Set> sets = {{"toon (bundled)", bundledBotPath()},
                           {"Rosie", rosie_opt.value_or(shared + "/rosie")},
                           {"ALICE", alice_opt.value_or(shared + "/alice")}};
  BenchReport table("dialog");
  table.line("bench dialog: load (best of 3) and reply times\n");
  table.line("  %-15s %8s %11s %10s %13s %10s\n", "bot", "files", "categories", "load ms",
             "categories/s", "memory MB");
  for (const Set& s : sets) {
    if (!std::filesystem::exists(s.path)) {
      table.line("  %-15s (not found: %s)\n", s.name.c_str(), s.path.c_str());
      continue;
    }
    double best = 1e9;
    dialog::LoadReport report;
    long memory = 0;
    for (int run = 0; run < 3; ++run) {
      const long before = residentKb();
      const auto t0 = std::chrono::steady_clock::now();
      dialog::Bot bot;
      report = bot.load(s.path);
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      memory = std::max(memory, residentKb() - before);
      best = std::min(best, t);
      keep(bot);
    }
    table.figure(figureKey(s.name + " categories"), static_cast<double>(report.categories));
    table.figure(figureKey(s.name + " load ms"), best * 1e3);
    table.figure(figureKey(s.name + " memory mb"), static_cast<double>(memory) / 1024.0);
    table.line("  %-15s %8zu %11zu %10.1f %13.0f %10.1f\n", s.name.c_str(), report.files,
               report.categories, best * 1e3, static_cast<double>(report.categories) / best,
               static_cast<double>(memory) / 1024.0);
  }
  // Reply times with each bot's full substitution tables in force.
  const std::vector<std::string> inputs = mixedInputs();
  table.line("  reply times over %zu mixed inputs, 5 passes:\n", inputs.size());
  table.line("  %-15s %12s %12s %12s\n", "bot", "median us", "p99 us", "max us");
  for (const Set& s : sets) {
    if (!std::filesystem::exists(s.path)) continue;
    dialog::Options options;
    options.seed = 11;
    dialog::Bot bot(options);
    bot.load(s.path);
    std::vector<double> us;
    for (int pass = 0; pass < 5; ++pass) {
      dialog::Session session;
      for (const std::string& in : inputs) {
        const auto t0 = std::chrono::steady_clock::now();
        const dialog::Reply r = bot.respond(session, in);
        us.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count());
        keep(r);
      }
    }
    std::sort(us.begin(), us.end());
    table.figure(figureKey(s.name + " reply median us"), us[us.size() / 2]);
    table.figure(figureKey(s.name + " reply p99 us"), us[us.size() * 99 / 100]);
    table.line("  %-15s %12.1f %12.1f %12.1f\n", s.name.c_str(), us[us.size() / 2],
               us[us.size() * 99 / 100], us.back());
  }
  return conversationShares(table, talk_opt.value_or(dataDir() + "/tests/dialog"));
}

}  // namespace toon::cli
