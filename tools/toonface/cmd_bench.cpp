// toonface bench: speed of a stage beside a baseline measured in the same run.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench.h"
#include "command.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface bench fap [--mb N] [--runs R]\n"
    "      parses a generated N MB .fap stream (100, at most 256) and reports MB/s beside a\n"
    "      baseline that only reads the same file and counts its lines; best of R runs (3)\n"
    "  toonface bench deform [--frames N] [--face F]...\n"
    "      ns per vertex per frame of the deformation (positions; with normals) for each face,\n"
    "      beside a dense 66-target blendshape product (Eigen) and a copy of the same bytes\n"
    "  toonface bench dialog [--rosie DIR] [--alice DIR] [--conversations DIR]\n"
    "      load time, categories per second and memory for the bundled bot, Rosie and ALICE\n"
    "      (from ../shared/corpora/aiml), median / p99 reply times over mixed inputs, and the\n"
    "      share of acceptable replies of the bundled bot over the first-conversation sets\n"
    "      (DIR/first_conversations*.txt; tests/dialog), the held-out part apart, with the 20\n"
    "      worst exchanges\n"
    "  toonface bench render [--face F] [--frames N] [--samples N]\n"
    "      frames per second offscreen at 640x480 and 1280x720 (deformation + draw + readback),\n"
    "      the share of each step, and the GL floor (clear + readback of an empty frame), with\n"
    "      the post-pass anti-aliasing (what every output uses), N-sample MSAA (4) and neither:\n"
    "      the cost of each as a ratio to the frame without\n"
    "  toonface bench video [--face F] [--runs N]\n"
    "      a spoken sentence (6 s) exported to MP4 as say --out does it, in x real time (median\n"
    "      of N runs: 3), beside its parts alone in the same run: the speech, the face's load,\n"
    "      the frames drawn with nothing encoding them, ffmpeg encoding the same frames\n"
    "  toonface bench speech [--voice V] [--face F]\n"
    "      espeak-ng's speed (x real time), latency from text to the first audio sample and to\n"
    "      the first mouth frame, and viseme onsets against the phoneme events (ms)\n"
    "  toonface bench chat [--rounds N] [--face F] [--device]\n"
    "      a scripted conversation (16 lines, N rounds: 3): ms from Enter to the bot's reply, the\n"
    "      first audio sample and the first mouth motion, beside espeak-ng's own first audio\n"
    "      (into the null sink; --device: the sound device, its buffer included)\n"
    "  toonface bench serve [--clients N] [--turns N]\n"
    "      the load test of toonface serve on loopback: N clients (20) at once, each a\n"
    "      conversation of N turns (10) that listens to each reply before the next line: ms from\n"
    "      a line sent to its reply, first audio and first FAP frame (p50, p95) beside one client\n"
    "      alone, every reply checked whole; then the same clients with no pause between turns;\n"
    "      the FAP stream's kbit/s at 25 fps and the process's memory\n";

int run(Args& args) {
  return runVerb(args,
                 {{"fap", benchFap},
                  {"deform", benchDeform},
                  {"dialog", benchDialog},
                  {"render", benchRender},
                  {"speech", benchSpeech},
                  {"chat", benchChat},
                  {"serve", benchServe},
                  {"video", benchVideo}},
                 kHelp);
}

}  // namespace

const Command& benchCommand() {
  static const Command c{"bench", "measure a stage's speed against a baseline in the same run",
                         kHelp, run};
  return c;
}

}  // namespace toon::cli
