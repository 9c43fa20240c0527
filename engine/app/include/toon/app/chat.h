// The main job: a conversation with the cartoon face. The bot answers, the face speaks the answer
// with lip-sync and the bot's mood, and idles between turns; in a window with sound and an input
// line, or headless: lines from stdin, replies to stdout, each turn written as a video. Each turn
// is a talk::runTurn; the window and the headless loop are its listeners.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdio>
#include <functional>
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "toon/app/scene.h"
#include "toon/base/result.h"
#include "toon/render/renderer.h"
#include "toon/talk/responders.h"
#include "toon/talk/turn.h"
#include "toon/talk/voice.h"

namespace toon::app {

struct ChatOptions {
  std::string face;                  // .glb/.gltf
  std::string sets;                  // viseme and emotion sets folder
  std::string bot;                   // AIML bot folder
  talk::ResponderOptions responder;  // a chat-completions endpoint before the bot, or none
  std::string learnf;  // where <learnf> keeps what the bot learns (learnf.aiml); empty: refused
  speech::VoiceOptions voice;
  std::string out_dir = "toonface-out";  // headless: one video per turn here
  std::string take_kind;  // headless: each turn's take kind as a name's extension ("glb", "html",
                          // …: what app::takeFormat reads); empty: mp4 (PNG frames without ffmpeg)
  std::string log;  // appends the conversation here; empty: no transcript
  double fps = 25.0;
  render::RenderOptions render;  // headless videos' size
  bool null_audio = false;       // window: play into the null sink even where there is sound
  uint32_t seed = 0;             // the bot's <random> choices; 0: from the system
  float intensity = talk::kDefaultMoodIntensity;  // × the bot's mood intensity (0..1.5)
  float articulation = 1.0f;                      // × the viseme sets (0..1.5; anim::articulated)
};

// Where the chat's notices go (the CLI prints them, or keeps them quiet).
using Notify = std::function<void(const std::string&)>;

// The face, the voice and one conversation with the bot: what a chat window or a headless chat
// talks with.
class Chat {
 public:
  // Loads the face, the sets and the bot; a bot with errors still starts with what loaded (the
  // problems go to `notices`), a bot with nothing loaded or a missing face fails.
  static base::Result<std::unique_ptr<Chat>> open(const ChatOptions& options,
                                                  std::vector<std::string>& notices);

  // The bot's answer to a (sanitised) line, spoken: a streaming responder (a chat-completions
  // endpoint) sentence by sentence as they arrive, `listener` hearing each as it is made.
  base::Result<talk::Turn> respond(const std::string& line, talk::TurnListener& listener);
  base::Result<talk::Turn> respond(const std::string& line);

  // Appends the turn to the transcript (--log), if there is one; a transcript that can no longer
  // be written is said once through `notice`.
  void log(const talk::Turn& turn, const Notify& notice);

  const Scene& scene() const { return scene_; }
  const ChatOptions& options() const { return options_; }
  std::string botName() const { return conversation_->name(); }

 private:
  Chat() = default;
  ChatOptions options_;
  Scene scene_;
  std::unique_ptr<talk::Conversation> conversation_;
  std::unique_ptr<talk::EspeakVoice> voice_;
  talk::TurnOptions turn_options_;
  bool log_failed_ = false;  // the notice that the transcript cannot be written, once
};

// Headless chat: reads lines from `in` until its end or "quit", writes replies (and each turn's
// take path) to `out`, notices to `notice`. Fails where the output folder cannot be made.
base::Status chatHeadless(Chat& chat, std::istream& in, std::FILE* out, const Notify& notice);

// Chat in a window with sound, notices to `notice`; fails where no window can be opened.
base::Status chatInWindow(Chat& chat, const Notify& notice);

}  // namespace toon::app
