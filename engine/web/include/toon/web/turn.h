// One turn of a web session, streamed: the bot's reply as text, then the speech's audio chunks as
// espeak-ng makes them and the FAP frames (25 a second, on the turn's audio timeline) as soon as
// the phonemes under them are known, then the frames of the tail, then the end.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "toon/anim/animator.h"
#include "toon/app/scene.h"
#include "toon/base/notices.h"
#include "toon/dialog/bot.h"
#include "toon/speech/synthesizer.h"

namespace toon::web {

// What every session shares: the scene, the bot (one graph; each session its own predicates),
// the voice and the bounds of a reply.
struct Shared {
  app::Scene scene;
  dialog::Bot bot;
  std::mutex bot_mutex;  // Bot::respond changes the bot (learning, its random choices)
  speech::VoiceOptions voice;
  double fps = 25.0;
  float intensity = 1.2f;
  float articulation = 1.0f;
  size_t reply_bytes = 1000;
  double speech_seconds = 30.0;
};

// One connection's conversation.
struct Conversation {
  dialog::Session bot;
  anim::Animator animator;                       // idle on; speech and mood set per turn
  std::chrono::steady_clock::time_point opened;  // the animator's clock counts from here
  base::NoticesOnce said;
  uint16_t turns = 0;
};

// Sends one WebSocket message (opcode 1 text, 2 binary); false where the connection is gone.
using Send = std::function<bool(int opcode, std::span<const uint8_t> bytes)>;

struct TurnFigures {
  double bot_ms = 0;          // line → reply text sent
  double first_audio_ms = 0;  // line → first audio chunk sent
  double first_fap_ms = 0;    // line → first FAP frame sent
  double seconds = 0;         // the speech
  int64_t frames = 0;         // FAP frames sent (speech and tail)
  int64_t fap_bytes = 0;      // their messages' bytes
  int64_t audio_bytes = 0;
  bool delivered = false;  // the end was sent
  double clock_start = 0;  // s: where the turn's audio timeline starts on the session's clock
};

// After the speech, frames go on this long: the mood is held a second, then fades.
constexpr double kTailSeconds = 1.5;

// Answers `line` (accepted: valid UTF-8, trimmed, within the line limit) in `conversation` and
// streams the turn through `send`.
TurnFigures streamTurn(Shared& shared, Conversation& conversation, const std::string& line,
                       const Send& send);

// The sentences of a reply as they are spoken one by one: split after '.', '!' or '?' followed by a
// space (or the end), leading spaces dropped; at least one.
std::vector<std::string> spokenSentences(std::string_view text);

// Opens a conversation: the animator with the shared scene's sets, idle on.
Conversation openConversation(const Shared& shared);

}  // namespace toon::web
