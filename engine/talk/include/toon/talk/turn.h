// One turn of a conversation, for every face toonface shows: the responder's reply → its sentences
// → a voice → phonemes → visemes → the speech track, streamed to a listener as it is made (the
// text and mood, notices, audio chunks, the track as far as it is settled, each sentence's speech)
// and returned whole. The chat's window, headless chat, say and serve all run turns through here.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "toon/base/notices.h"
#include "toon/base/result.h"
#include "toon/dialog/responder.h"
#include "toon/fap/expression.h"
#include "toon/lipsync/coarticulation.h"
#include "toon/talk/limits.h"
#include "toon/talk/spoken.h"
#include "toon/talk/voice.h"

namespace toon::talk {

struct TurnOptions {
  size_t reply_bytes = kReplyBytes;         // a longer reply is cut at a character boundary
  double speech_seconds = kSpeechSeconds;   // the reply's speech stops here
  float intensity = kDefaultMoodIntensity;  // × the responder's mood intensity (0..1.5)
  // Speak a reply that comes whole sentence by sentence (serve: the process's one espeak-ng is
  // held a sentence at a time, so other sessions' sentences come between) rather than in one
  // utterance (espeak-ng's own prosody across the sentences). A reply that streams in (a
  // language model's) is always spoken sentence by sentence, as it comes.
  bool by_sentence = false;
  lipsync::CoarticulationOptions coarticulation;
};

struct Turn {
  int number = 0;     // 1, 2, … in its conversation
  std::string input;  // the line answered
  std::string reply;  // what the face says (as far as it got)
  std::optional<fap::Expression> mood;
  float mood_intensity = 0.0f;       // the responder's × TurnOptions::intensity, at most 1.5
  Spoken spoken;                     // the whole turn's audio and track, from its first sample
  std::vector<std::string> notices;  // the responder's and the voice's, each once a conversation
  bool stopped = false;  // the listener stopped it (a connection gone): the rest was not spoken
  // Latency from the line to: the reply's text known, the voice's first audio, speech and track
  // ready (ms).
  double bot_ms = 0, first_audio_ms = 0, ready_ms = 0;
};

// What a turn tells as it goes. Every call comes on the thread that runs the turn; those that
// return bool stop the turn when they return false.
class TurnListener {
 public:
  virtual ~TurnListener() = default;
  // The reply begins: `turn` holds its mood and its text as far as it is known (all of it, unless
  // the responder streams: then its first sentence). Once a turn, before any audio.
  virtual bool started(const Turn& /*turn*/) { return true; }
  // A streamed reply's next sentence, about to be spoken (`turn.reply` holds it already).
  virtual bool sentence(std::string_view /*text*/, const Turn& /*turn*/) { return true; }
  // A notice for the user (each once a conversation), also kept in Turn::notices.
  virtual bool notice(const std::string& /*text*/) { return true; }
  // Audio as the voice makes it: `pcm` from sample `first` of the turn's audio.
  virtual bool audio(std::span<const int16_t> /*pcm*/, int64_t /*first*/) { return true; }
  // Whether settled() is wanted: the track is then worked out again at every audio chunk.
  virtual bool wantsSettled() const { return false; }
  // The turn's track as far as it is known (seconds from its first sample) and the time before
  // which it will not change any more: frames sampled before `until` are final.
  virtual bool settled(const fap::VisemeTrack& /*track*/, double /*until*/) { return true; }
  // A piece of the reply is spoken (a sentence, or the whole reply): its audio and track from
  // its first sample, which is `start` seconds into the turn.
  virtual bool spoken(const Spoken& /*piece*/, double /*start*/, const Turn& /*turn*/) {
    return true;
  }
};

// One conversation: who answers, what was said to the user already, the turns so far.
class Conversation {
 public:
  // `streams`: the responder hands on sentences before its reply is whole (a language model).
  Conversation(std::unique_ptr<dialog::Responder> responder, bool streams)
      : responder_(std::move(responder)), streams_(streams) {}
  std::string name() const { return responder_->name(); }

 private:
  friend base::Result<Turn> runTurn(Conversation&, std::string_view, Voice&, const TurnOptions&,
                                    TurnListener&);
  std::unique_ptr<dialog::Responder> responder_;
  bool streams_ = false;
  base::NoticesOnce said_;
  int turns_ = 0;
};

// Answers `line` (already made safe: talk::sanitizeInput or web::acceptedLine) in `conversation`
// and speaks the reply with `voice`, telling `listener` as it goes. Fails where the voice fails;
// a listener that stops the turn gives the turn as far as it got, `stopped` set.
base::Result<Turn> runTurn(Conversation& conversation, std::string_view line, Voice& voice,
                           const TurnOptions& options, TurnListener& listener);

}  // namespace toon::talk
