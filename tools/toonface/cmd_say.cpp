// toonface say: the face speaks a text with lip-sync, in a window with sound, or into a video with
// sound, a WAV, a .fap stream or PNG frames; toonface voices lists espeak-ng's voices.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "scene_arg.h"
#include "toon/anim/layers.h"
#include "toon/app/player.h"
#include "toon/app/say_window.h"
#include "toon/app/take.h"
#include "toon/fap/fap_file.h"
#include "toon/render/offscreen.h"
#include "toon/talk/responders.h"
#include "toon/talk/staging.h"
#include "toon/talk/turn.h"

namespace toon::cli {
namespace {

constexpr std::string_view kSayHelp =
    "usage:\n"
    "  toonface say \"TEXT\" [--voice V] [--rate WPM] [--mood M] [--face F] [--fps N] [--size "
    "WxH]\n"
    "               [--pitch 0..100] [--volume 0..200]\n"
    "               [--out x.mp4|x.wav|x.fap|x.glb|x.html|x.tsv|x.json|DIR/]\n"
    "               [--intensity 0..1.5] [--articulation 0..1.5] [--null-audio]\n"
    "      speaks TEXT with lip-sync: in a window with sound where there is a display (the null\n"
    "      sink where there is no sound card), otherwise, or with --out, written as a video with\n"
    "      sound (H.264 + AAC), the audio alone (.wav), the FAP stream (.fap, at --fps, 25; every\n"
    "      frame sends every FAP the take moves), the face as animated glTF (.glb: morph targets\n"
    "      and an animation; the sound beside it as .wav), a web page that plays it with sound\n"
    "      (.html, self-contained), Rhubarb Lip Sync mouth cues (.tsv, .json; the sound beside\n"
    "      them) or a folder of PNG frames and audio.wav (a name ending in /, or an existing\n"
    "      folder; any other name is refused). --voice: a language or voice (en-us; toonface\n"
    "      voices lists them); --mood joy|sadness|anger|fear|disgust|surprise, shown at\n"
    "      --intensity × its emotion set (0 none, 1 the set as made, 1.2 by default: a cartoon's\n"
    "      overstatement, up to 1.5); --articulation scales the mouth shapes of speech (0.6\n"
    "      subtle, 1 by default: the cartoon sets as made, up to 1.5 broader).\n";

constexpr std::string_view kVoicesHelp =
    "usage:\n"
    "  toonface voices\n"
    "      lists espeak-ng's installed voices: the language (what say's voice option takes), the\n"
    "      name, the file\n";

int say(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kSayHelp.data(), 1, kSayHelp.size(), stdout);
    return 0;
  }
  const SceneArgs scene_args = takeSceneArgs(args);
  speech::VoiceOptions voice;
  voice.voice = args.option("--voice").value_or("en-us");
  const std::optional<int64_t> rate = args.integer("--rate", 80, 450, voice.rate);
  const std::optional<int64_t> pitch = args.integer("--pitch", 0, 100, voice.pitch);
  const std::optional<int64_t> volume = args.integer("--volume", 0, 200, voice.volume);
  const std::optional<std::string> mood_name = args.option("--mood");
  const std::optional<double> intensity =
      args.number("--intensity", 0, anim::kMaxExaggeration, talk::kDefaultMoodIntensity);
  const std::optional<double> articulation =
      args.number("--articulation", 0, anim::kMaxExaggeration, 1.0);
  std::optional<std::string> out = outOption(args);
  const std::optional<double> fps = fpsOption(args);
  const bool null_audio = args.flag("--null-audio");
  const std::optional<std::string> text = args.shift();
  if (!args.finish()) return 2;
  if (!text) return usageError(args, "needs the TEXT to say (see --help)");
  if (text->find_first_not_of(" \t\r\n") == std::string::npos)
    return usageError(args, "the TEXT is empty: nothing to say");
  voice.rate = static_cast<int>(*rate);
  voice.pitch = static_cast<int>(*pitch);
  voice.volume = static_cast<int>(*volume);
  std::optional<fap::Expression> mood;
  if (mood_name) {
    mood = fap::expressionByName(*mood_name);
    if (!mood)
      return usageError(args, "--mood must be one of joy sadness anger fear disgust surprise");
  }
  std::optional<app::TakeFormat> format;
  if (out) {
    auto f = app::takeFormat(*out);
    if (!f) return usageError(args, f.error().text());
    format = f.value();
  }
  render::RenderOptions options;
  if (!applySize(args, scene_args, options)) return 2;

  // A video (the headless default) is drawn once the speech is made: the GL driver loads meanwhile.
  if (format ? *format == app::TakeFormat::video || *format == app::TakeFormat::frames
             : !app::windowAvailable()) {
    render::OffscreenContext::warmUp();
  }
  // A turn whose reply is the text: the one pipeline chat and serve speak through.
  std::optional<dialog::Mood> said_mood;
  if (mood) said_mood = dialog::Mood{std::string(fap::expressionInfo(*mood).name), 1.0f};
  talk::Conversation conversation(std::make_unique<talk::FixedReply>(*text, said_mood), false);
  talk::EspeakVoice espeak(voice);
  talk::TurnOptions turn_options;
  turn_options.reply_bytes = talk::kSayTextBytes;
  turn_options.speech_seconds = talk::kSaySpeechSeconds;
  turn_options.intensity = static_cast<float>(*intensity);
  talk::TurnListener nobody;
  auto turn = talk::runTurn(conversation, *text, espeak, turn_options, nobody);
  if (!turn) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), turn.error().text().c_str());
    return 1;
  }
  const talk::Turn& t = turn.value();
  for (const std::string& n : t.notices)
    notice(args, n);
  const speech::Utterance& u = t.spoken.utterance;
  const audio::Pcm sound = app::pcmOf(u);
  app::Take take;
  take.duration = u.seconds();
  take.fps = *fps;
  take.sound = &sound;
  take.render = options;
  take.label = "say";
  // The sound alone needs no face.
  std::optional<app::Scene> scene;
  anim::Animator animator;
  if (format != app::TakeFormat::wav) {
    scene = loadSceneOrSay(scene_args);
    if (!scene) return 1;
    animator = talk::animatorFor(scene->sets, static_cast<float>(*articulation));
    animator.speech = t.spoken.track;
    talk::setMood(animator, scene->sets, t.mood, t.mood_intensity, 0.0, u.seconds());
    take.scene = &*scene;
  }
  take.sample = [&animator](double at) { return anim::frameAt(animator, at); };
  if (!out) {
    out = app::headlessTakePath("say");
    if (out) notice(args, "no display; writing " + *out + " instead");
  }
  if (out) {
    auto r = app::writeTake(take, *out);
    if (!r) {
      std::fprintf(stderr, "%s\n", r.error().text().c_str());
      return 1;
    }
    std::printf("%s%s\n", app::takeSummary(take, r.value()).c_str(),
                r.value().format == app::TakeFormat::wav
                    ? (", " + std::to_string(u.phonemes.size()) + " phonemes").c_str()
                    : "");
    return 0;
  }
  // Live: the audio device's position is the clock.
  if (base::Status s =
          app::sayInWindow(*scene, animator, t.spoken, t.mood, t.mood_intensity, null_audio,
                           [&args](const std::string& n) { notice(args, n); });
      !s) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), s.error().text().c_str());
    return 1;
  }
  return 0;
}

int voices(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kVoicesHelp.data(), 1, kVoicesHelp.size(), stdout);
    return 0;
  }
  if (!args.finish()) return 2;
  auto list = speech::voices();
  if (!list) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), list.error().text().c_str());
    return 1;
  }
  std::printf("%-14s %-28s %s\n", "language", "name", "file");
  for (const speech::Voice& v : list.value())
    std::printf("%-14s %-28s %s\n", v.language.c_str(), v.name.c_str(), v.file.c_str());
  return 0;
}

}  // namespace

const Command& sayCommand() {
  static const Command c{"say", "speak a text with lip-sync, in a window or to video/WAV/.fap",
                         kSayHelp, say};
  return c;
}

const Command& voicesCommand() {
  static const Command c{"voices", "list the installed espeak-ng voices", kVoicesHelp, voices};
  return c;
}

}  // namespace toon::cli
