// toonface bench chat: a scripted conversation with the bundled face and bot, timing each turn from
// Enter to the first audio sample and the first mouth motion, beside espeak-ng's own time to its
// first audio (the baseline, measured in the same turn).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "bench.h"
#include "data_dir.h"
#include "scene_arg.h"
#include "toon/app/chat.h"
#include "toon/audio/output.h"
#include "toon/speech/synthesizer.h"

namespace toon::cli {
namespace {

constexpr const char* kScript[] = {"hello",
                                   "what is your name?",
                                   "my name is Ada",
                                   "how are you?",
                                   "tell me a joke",
                                   "what can you do?",
                                   "what is a viseme?",
                                   "do you like music?",
                                   "what is my name?",
                                   "are you a robot?",
                                   "why?",
                                   "I am happy today",
                                   "tell me another joke",
                                   "what colour do you like?",
                                   "thank you",
                                   "goodbye"};

}  // namespace

int benchChat(Args& args) {
  const SceneArgs scene_args = takeSceneArgs(args);
  const std::optional<int64_t> rounds_opt = args.integer("--rounds", 1, 1000, 3);
  const bool device = args.flag("--device");
  if (!args.finish()) return 2;
  const int rounds = static_cast<int>(*rounds_opt);
  if (rounds < 1) return usageError(args, "--rounds must be at least 1");
  app::ChatOptions o;
  o.face = scene_args.face;
  o.sets = scene_args.sets;
  o.bot = bundledBotPath();
  o.seed = 1;
  std::vector<std::string> notices;
  auto c = app::Chat::open(o, notices);
  if (!c) {
    std::fprintf(stderr, "%s\n", c.error().text().c_str());
    return 1;
  }
  // The live path's audio: one stream for the conversation (the null sink, or with --device the
  // sound device, whose buffer then counts).
  std::string notice;
  std::unique_ptr<audio::Output> out = audio::Output::open(speech::kSampleRate, notice, !device);
  if (device && out->isNull()) {
    std::fprintf(stderr, "%s: --device, but %s\n", args.program().c_str(), notice.c_str());
    return 1;
  }
  if (device) {
    // Let the stream get going (PulseAudio takes a second or two), as a live session has.
    const int64_t start = out->framesConsumed();
    for (int i = 0; i < 400 && out->framesConsumed() < start + speech::kSampleRate / 2; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  (void)c.value()->respond("warm up");  // espeak loads its voice once
  std::vector<double> bot, espeak, ready, audio_due, mouth, overhead;
  using Clock = std::chrono::steady_clock;
  for (int r = 0; r < rounds; ++r) {
    for (const char* line : kScript) {
      const auto enter = Clock::now();
      auto turn = c.value()->respond(line);
      if (!turn) {
        std::fprintf(stderr, "%s\n", turn.error().text().c_str());
        return 1;
      }
      out->clear();
      const int64_t start = out->enqueue(turn.value().spoken.utterance.pcm);
      // When the first sample is heard: the clock (consumed − latency) reaches its frame.
      const double waiting =
          static_cast<double>(start - (out->framesConsumed() - out->latencyFrames())) /
          out->sampleRate();
      const double now_ms = std::chrono::duration<double, std::milli>(Clock::now() - enter).count();
      const double due = now_ms + 1000.0 * waiting;
      // The mouth moves from the track's first key (one anticipation before the sound), but not
      // before the track exists.
      const double first_key = turn.value().spoken.track.keys.empty()
                                   ? 0.0
                                   : turn.value().spoken.track.keys.front().time;
      bot.push_back(turn.value().bot_ms);
      espeak.push_back(turn.value().first_audio_ms - turn.value().bot_ms);
      ready.push_back(turn.value().ready_ms);
      audio_due.push_back(due);
      mouth.push_back(std::max(now_ms, due + 1000.0 * first_key));
      overhead.push_back(due - turn.value().first_audio_ms);
    }
  }
  BenchReport report("chat");
  report.line("bench chat: %d turns of a scripted conversation with %s (%s)\n",
              static_cast<int>(bot.size()), c.value()->botName().c_str(), notice.c_str());
  report.line("  %-44s %9s %9s %9s\n", "ms from Enter", "median", "p90", "max");
  auto row = [&report](const char* what, const std::vector<double>& v) {
    report.figure(figureKey(std::string(what) + " median ms"), percentile(v, 0.5));
    report.figure(figureKey(std::string(what) + " p90 ms"), percentile(v, 0.9));
    report.line("  %-44s %9.2f %9.2f %9.2f\n", what, percentile(v, 0.5), percentile(v, 0.9),
                percentile(v, 1.0));
  };
  row("bot reply (AIML)", bot);
  row("espeak-ng to its first audio (baseline)", espeak);
  row("speech and viseme track ready", ready);
  row("first audio sample due at the device", audio_due);
  row("first mouth motion", mouth);
  row("beyond espeak's first audio (target < 50)", overhead);
  report.line(
      "  (a sound card adds its buffer; PulseAudio adds ~160 ms of pre-fill, measured and\n"
      "   subtracted by the clock, and 1-2 s once when the stream opens)\n");
  return 0;
}

}  // namespace toon::cli
