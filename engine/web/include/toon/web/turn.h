// One turn of a web session, streamed: talk::runTurn with a listener that sends the reply's text
// and mood, the audio chunks as the voice makes them and the FAP frames (25 a second, on the
// turn's audio timeline) as soon as the phonemes under them are settled, then the frames of the
// tail, then the end.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "toon/anim/animator.h"
#include "toon/base/result.h"
#include "toon/fap/expression_sets.h"
#include "toon/talk/responders.h"
#include "toon/talk/turn.h"
#include "toon/talk/voice.h"

namespace toon::web {

// What every session talks with: the face's sets, the one bot (each session its own predicates),
// what answers beside it, the voice, and the options of a turn and of its frames.
struct TalkSetup {
  fap::ExpressionSets sets;
  std::shared_ptr<dialog::SharedBot> bot;
  talk::ResponderOptions responder;
  talk::EspeakVoice voice{speech::VoiceOptions{}};
  talk::TurnOptions turn = [] {
    talk::TurnOptions o;
    o.by_sentence = true;  // espeak-ng is held a sentence at a time: other sessions come between
    return o;
  }();
  double fps = 25.0;
  float articulation = 1.0f;
};

// One connection's session: its conversation and the animator its frames are sampled from.
struct Session {
  talk::Conversation conversation;
  anim::Animator animator;                       // idle on; speech and mood set per turn
  std::chrono::steady_clock::time_point opened;  // the animator's clock counts from here
};

// Opens a session: its own responder (the shared bot, behind the endpoint where there is one)
// and the animator with the sets, idle on. Fails on a responder URL that cannot be used.
base::Result<Session> openSession(const TalkSetup& setup);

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

// Answers `line` (accepted: valid UTF-8, trimmed, within the line limit) in `session` and
// streams the turn through `send`.
TurnFigures streamTurn(TalkSetup& setup, Session& session, const std::string& line,
                       const Send& send);

}  // namespace toon::web
