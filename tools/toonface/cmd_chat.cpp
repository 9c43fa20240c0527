// toonface chat: talk with the cartoon face — the main job, what tools/run starts.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <iostream>

#include "command.h"
#include "data_dir.h"
#include "scene_arg.h"
#include "toon/anim/layers.h"
#include "toon/app/chat.h"
#include "toon/app/player.h"
#include "toon/app/take.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface chat [--face F] [--bot DIR] [--learnf DIR] [--voice V] [--log FILE] [--headless]\n"
    "                [--out DIR] [--take KIND] [--size WxH] [--fps N] [--null-audio] [--seed N]\n"
    "                [--intensity 0..1.5] [--articulation 0..1.5]\n"
    "                [--responder URL [--model NAME]]\n"
    "      talk with the face (pip) and the bundled bot (Toony): type a line, the bot answers,\n"
    "      the face says it with lip-sync and the bot's mood, and idles between turns.\n"
    "      In a window with sound where there is a display (Esc or 'quit' ends). Headless (no\n"
    "      display, or --headless): lines from stdin, replies to stdout, each turn written as a\n"
    "      lip-synced video with sound into DIR (./toonface-out; PNG frames and a WAV where "
    "ffmpeg\n"
    "      is missing), its path printed; --take glb|html|tsv|json|wav|fap|mkv|mov writes each\n"
    "      turn as that kind of take instead (as say --out names them), with its .fap beside it.\n"
    "      --log appends the conversation to FILE. --learnf: where\n"
    "      <learnf> keeps what the bot learns (DIR/learnf.aiml; without it <learnf> is refused).\n"
    "      --intensity scales the bot's moods (1.2 by default: a cartoon's overstatement of the\n"
    "      emotion sets; 1 as made); --articulation the mouth shapes of speech (0.6 subtle, 1).\n";

int run(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kHelp.data(), 1, kHelp.size(), stdout);
    return 0;
  }
  const SceneArgs scene_args = takeSceneArgs(args);
  app::ChatOptions o;
  o.face = scene_args.face;
  o.sets = scene_args.sets;
  o.bot = args.option("--bot").value_or(bundledBotPath());
  o.learnf = args.option("--learnf").value_or("");
  o.responder.url = args.option("--responder").value_or("");
  o.responder.model = args.option("--model").value_or("");
  o.voice.voice = args.option("--voice").value_or("en-us");
  o.log = args.option("--log").value_or("");
  o.out_dir = args.option("--out").value_or("toonface-out");
  o.take_kind = args.option("--take").value_or("");
  const std::optional<int64_t> seed = args.integer("--seed", 0, UINT32_MAX, 0);
  const std::optional<double> intensity =
      args.number("--intensity", 0, anim::kMaxExaggeration, talk::kDefaultMoodIntensity);
  const std::optional<double> articulation =
      args.number("--articulation", 0, anim::kMaxExaggeration, 1.0);
  const std::optional<double> fps = fpsOption(args);
  const bool headless_flag = args.flag("--headless");
  o.null_audio = args.flag("--null-audio");
  if (!args.finish()) return 2;
  if (!o.responder.model.empty() && o.responder.url.empty())
    return usageError(args, "--model goes with --responder");
  if (!o.take_kind.empty()) {
    if (auto f = app::takeFormat("turn." + o.take_kind);
        !f || o.take_kind.find_first_of("/.") != std::string::npos) {
      return usageError(args, "--take must be mp4, mkv, mov, wav, fap, glb, html, tsv or json");
    }
  }
  o.fps = *fps;
  o.seed = static_cast<uint32_t>(*seed);
  o.intensity = static_cast<float>(*intensity);
  o.articulation = static_cast<float>(*articulation);
  o.render.width = 480;
  o.render.height = 360;
  if (!applySize(args, scene_args, o.render)) return 2;

  const bool headless = headless_flag || !app::windowAvailable();
  if (headless) {
    notice(args, std::string("headless") + (headless_flag ? "" : " (no display)") +
                     ": type a line and press Enter; replies are printed and each turn is written "
                     "as " +
                     (o.take_kind.empty() ? std::string("a video") : "a ." + o.take_kind) +
                     " and a .fap into " + o.out_dir + "/ (quit or Ctrl-D ends)");
  }
  std::vector<std::string> notices;
  auto chat = app::Chat::open(o, notices);
  for (const std::string& n : notices)
    notice(args, n);
  if (!chat) {
    std::fprintf(stderr, "%s\n", chat.error().text().c_str());
    if (chat.error().file == o.face) {
      std::fprintf(stderr,
                   "(the bundled faces, by name or path: toonface face list; they live in %s)\n",
                   (dataDir() + "/faces/models").c_str());
    }
    return 1;
  }
  const app::Notify say = [&args](const std::string& n) { notice(args, n); };
  if (!headless) {
    base::Status s = app::chatInWindow(*chat.value(), say);
    if (s) return 0;
    std::fprintf(stderr, "toonface chat: %s; going on headless\n", s.error().text().c_str());
  }
  if (base::Status s = app::chatHeadless(*chat.value(), std::cin, stdout, say); !s) {
    std::fprintf(stderr, "toonface chat: %s\n", s.error().text().c_str());
    return 1;
  }
  return 0;
}

}  // namespace

const Command& chatCommand() {
  static const Command c{"chat", "talk with the cartoon face (the main job; tools/run starts it)",
                         kHelp, run};
  return c;
}

}  // namespace toon::cli
