// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/talk/turn.h"

#include <doctest/doctest.h>

#include <cmath>

#include "toon/dialog/chat_stream.h"
#include "toon/talk/responders.h"

namespace toon::talk {
namespace {

constexpr const char* kBot = R"(<?xml version="1.0" encoding="UTF-8"?>
<aiml version="2.0">
<category><pattern>HELLO</pattern><template>Hello! I am Toony. Nice to meet you.</template></category>
<category><pattern>GOOD NEWS</pattern>
<template><oob><emotion intensity="0.5">joy</emotion></oob>That is wonderful!</template></category>
<category><pattern>LONG</pattern><template>One two three four five six seven eight nine ten.
Eleven twelve thirteen fourteen fifteen sixteen seventeen eighteen nineteen twenty.</template></category>
<category><pattern>*</pattern><template>I see.</template></category>
</aiml>
)";

std::shared_ptr<dialog::SharedBot> testBot() {
  auto b = std::make_shared<dialog::SharedBot>();
  dialog::Options o;
  o.seed = 1;
  b->bot = dialog::Bot(o);
  const dialog::LoadReport r = b->bot.loadText(kBot, "test.aiml");
  REQUIRE(r.problems.empty());
  return b;
}

Conversation botConversation() {
  return Conversation(std::make_unique<dialog::AimlResponder>(testBot()), false);
}

// Everything a listener hears, in order.
struct Recorder final : TurnListener {
  std::vector<std::string> events;  // "started", "sentence", "notice", "audio", "spoken", …
  std::vector<int16_t> pcm;
  bool audio_in_order = true;
  std::vector<std::pair<fap::VisemeTrack, double>> settles;
  std::vector<double> piece_starts;
  std::vector<std::string> sentences, notices;
  bool settle = false;
  int stop_after_audio = -1;  // stop the turn after this many audio chunks

  bool started(const Turn&) override {
    events.push_back("started");
    return true;
  }
  bool sentence(std::string_view text, const Turn&) override {
    events.push_back("sentence");
    sentences.emplace_back(text);
    return true;
  }
  bool notice(const std::string& text) override {
    events.push_back("notice");
    notices.push_back(text);
    return true;
  }
  bool audio(std::span<const int16_t> chunk, int64_t first) override {
    if (events.empty() || events.back() != "audio") events.push_back("audio");
    audio_in_order = audio_in_order && first == static_cast<int64_t>(pcm.size());
    pcm.insert(pcm.end(), chunk.begin(), chunk.end());
    return stop_after_audio < 0 || --stop_after_audio > 0;
  }
  bool wantsSettled() const override { return settle; }
  bool settled(const fap::VisemeTrack& track, double until) override {
    settles.emplace_back(track, until);
    return true;
  }
  bool spoken(const Spoken&, double start, const Turn&) override {
    events.push_back("spoken");
    piece_starts.push_back(start);
    return true;
  }
};

// A responder whose reply streams in: each sentence handed on before the next is made.
class Streaming final : public dialog::Responder {
 public:
  explicit Streaming(std::vector<std::string> parts, Recorder* heard = nullptr)
      : parts_(std::move(parts)), heard_(heard) {}
  std::string name() const override { return "streamer"; }
  std::vector<size_t> spoken_before;  // before each sentence: how many pieces were spoken

 protected:
  dialog::Reply answer(std::string_view, const dialog::SentenceSink& on_sentence) override {
    dialog::Reply r;
    const dialog::Mood mood{"surprise", 1.0f};
    for (const std::string& p : parts_) {
      if (heard_) spoken_before.push_back(heard_->piece_starts.size());
      if (on_sentence) on_sentence(p, mood);
      r.text += (r.text.empty() ? "" : " ") + p;
    }
    r.mood = mood;
    return r;
  }

 private:
  std::vector<std::string> parts_;
  Recorder* heard_;
};

EspeakVoice& voice() {
  static EspeakVoice v{speech::VoiceOptions{}};
  return v;
}

}  // namespace

TEST_CASE("talk sentences: one splitter for every output") {
  CHECK(dialog::sentences("Hello! I am Toony. Are you? yes") ==
        std::vector<std::string>{"Hello!", "I am Toony.", "Are you?", "yes"});
  CHECK(dialog::sentences("MPEG-4 has 2.5 things... really") ==
        std::vector<std::string>{"MPEG-4 has 2.5 things...", "really"});
}

TEST_CASE("runTurn: a whole reply is one utterance, heard as it is made") {
  Conversation c = botConversation();
  Recorder r;
  auto turn = runTurn(c, "hello", voice(), TurnOptions{}, r);
  REQUIRE_MESSAGE(turn, turn.error().text());
  const Turn& t = turn.value();
  CHECK(t.number == 1);
  CHECK(t.input == "hello");
  CHECK(t.reply == "Hello! I am Toony. Nice to meet you.");
  CHECK_FALSE(t.mood);
  CHECK_FALSE(t.stopped);
  REQUIRE(r.events.size() >= 3);
  CHECK(r.events.front() == "started");
  CHECK(r.events[1] == "audio");
  CHECK(r.events.back() == "spoken");
  CHECK(r.piece_starts == std::vector<double>{0.0});
  CHECK(r.audio_in_order);
  CHECK(r.pcm == t.spoken.utterance.pcm);
  CHECK(t.spoken.utterance.seconds() > 1.0);
  CHECK_FALSE(t.spoken.track.keys.empty());
  CHECK(t.bot_ms <= t.first_audio_ms);
  CHECK(t.first_audio_ms <= t.ready_ms);
  auto second = runTurn(c, "anything", voice(), TurnOptions{}, r);
  REQUIRE(second);
  CHECK(second.value().number == 2);
  CHECK(second.value().reply == "I see.");
}

TEST_CASE("runTurn: the bot's mood × the intensity, at most 1.5") {
  Conversation c = botConversation();
  TurnOptions o;
  o.intensity = 2.0f;
  TurnListener none;
  auto t = runTurn(c, "good news", voice(), o, none);
  REQUIRE(t);
  REQUIRE(t.value().mood);
  CHECK(*t.value().mood == fap::Expression::joy);
  CHECK(t.value().mood_intensity == doctest::Approx(1.0f));
  o.intensity = 4.0f;
  t = runTurn(c, "good news", voice(), o, none);
  CHECK(t.value().mood_intensity == doctest::Approx(1.5f));
}

TEST_CASE("runTurn: by sentence, each sentence a piece after the one before") {
  Conversation c = botConversation();
  TurnOptions o;
  o.by_sentence = true;
  Recorder r;
  auto turn = runTurn(c, "hello", voice(), o, r);
  REQUIRE(turn);
  const Turn& t = turn.value();
  REQUIRE(r.piece_starts.size() == 3);
  CHECK(r.piece_starts[0] == 0.0);
  CHECK(r.piece_starts[1] > 0.2);
  CHECK(r.piece_starts[2] > r.piece_starts[1]);
  CHECK(r.pcm == t.spoken.utterance.pcm);
  for (size_t k = 1; k < t.spoken.track.keys.size(); ++k)
    CHECK(t.spoken.track.keys[k].time > t.spoken.track.keys[k - 1].time);
}

TEST_CASE("runTurn: what is settled while the voice speaks stays as the whole track has it") {
  Conversation c = botConversation();
  TurnOptions o;
  o.by_sentence = true;
  Recorder r;
  r.settle = true;
  auto turn = runTurn(c, "long", voice(), o, r);
  REQUIRE(turn);
  const fap::VisemeTrack& whole = turn.value().spoken.track;
  REQUIRE(r.settles.size() > 5);
  double last = 0;
  for (const auto& [track, until] : r.settles) {
    CHECK(until >= last);  // settled time never goes back
    last = until;
    // A frame before `until` is sampled from the keys before it and the first key at or after
    // it: those are the whole track's, the same.
    size_t i = 0;
    for (; i < track.keys.size() && track.keys[i].time < until; ++i) {
      REQUIRE(i < whole.keys.size());
      CHECK(whole.keys[i].time == track.keys[i].time);
      CHECK(whole.keys[i].weight == track.keys[i].weight);
    }
    if (i < track.keys.size() && i < whole.keys.size()) {
      CHECK(whole.keys[i].time == track.keys[i].time);
      CHECK(whole.keys[i].weight == track.keys[i].weight);
    }
  }
  CHECK(last > 0.5 * turn.value().spoken.utterance.seconds());
}

TEST_CASE("runTurn: a listener that stops the turn stops the voice") {
  Conversation c = botConversation();
  Recorder r;
  r.stop_after_audio = 2;
  TurnOptions o;
  o.by_sentence = true;
  auto turn = runTurn(c, "long", voice(), o, r);
  REQUIRE(turn);
  CHECK(turn.value().stopped);
  CHECK(r.piece_starts.empty());  // not one sentence was spoken whole
  CHECK(r.pcm.size() < 22050);
}

TEST_CASE("runTurn: a reply's speech stops at the limit, and its text at the byte cap") {
  Conversation c = botConversation();
  TurnOptions o;
  o.speech_seconds = 0.5;
  Recorder r;
  auto turn = runTurn(c, "long", voice(), o, r);
  REQUIRE(turn);
  CHECK(turn.value().spoken.utterance.pcm.size() <= 11025);
  CHECK(r.pcm.size() == turn.value().spoken.utterance.pcm.size());
  o = TurnOptions{};
  o.reply_bytes = 12;
  Recorder cut;
  turn = runTurn(c, "long", voice(), o, cut);
  REQUIRE(turn);
  CHECK(turn.value().reply == "One two thre");
  CHECK(cut.notices == std::vector<std::string>{"a reply was cut to its first 12 bytes"});
  CHECK(turn.value().notices == cut.notices);
  // said once a conversation
  Recorder again;
  turn = runTurn(c, "long", voice(), o, again);
  CHECK(again.notices.empty());
  CHECK(turn.value().notices.empty());
}

TEST_CASE("runTurn: a streamed reply is spoken sentence by sentence as it comes") {
  Recorder r;
  auto streamer = std::make_unique<Streaming>(
      std::vector<std::string>{"Oh!", "A streamed hello.", "The rest came later."}, &r);
  Streaming& s = *streamer;
  Conversation c(std::move(streamer), true);
  auto turn = runTurn(c, "hi", voice(), TurnOptions{}, r);
  REQUIRE(turn);
  const Turn& t = turn.value();
  CHECK(t.reply == "Oh! A streamed hello. The rest came later.");
  REQUIRE(t.mood);
  CHECK(*t.mood == fap::Expression::surprise);
  // each sentence was spoken before the responder made the next
  CHECK(s.spoken_before == std::vector<size_t>{0, 1, 2});
  CHECK(r.sentences == std::vector<std::string>{"A streamed hello.", "The rest came later."});
  CHECK(r.events.front() == "started");
  CHECK(r.piece_starts.size() == 3);
  CHECK(c.name() == "streamer");
}

TEST_CASE("runTurn: say's fixed text, its mood at the intensity given") {
  Conversation c(std::make_unique<FixedReply>("Hello, I am Pip.", dialog::Mood{"joy", 1.0f}),
                 false);
  TurnOptions o;
  o.intensity = 0.7f;
  TurnListener none;
  auto t = runTurn(c, "Hello, I am Pip.", voice(), o, none);
  REQUIRE(t);
  CHECK(t.value().reply == "Hello, I am Pip.");
  CHECK(*t.value().mood == fap::Expression::joy);
  CHECK(t.value().mood_intensity == doctest::Approx(0.7f));
  // the text as the voice alone speaks it (espeak-ng's own state makes no two calls' samples
  // the same: compare lengths)
  auto alone = speak(voice(), "Hello, I am Pip.");
  REQUIRE(alone);
  CHECK(t.value().spoken.utterance.seconds() ==
        doctest::Approx(alone.value().utterance.seconds()).epsilon(0.1));
}

TEST_CASE("runTurn: a voice that is not installed is said once a conversation") {
  Conversation c = botConversation();
  speech::VoiceOptions options;
  options.voice = "xx-not-a-voice";
  EspeakVoice fallback(options);
  Recorder first, second;
  auto a = runTurn(c, "hello", fallback, TurnOptions{}, first);
  auto b = runTurn(c, "hello", fallback, TurnOptions{}, second);
  REQUIRE(a);
  REQUIRE(b);
  REQUIRE(first.notices.size() == 1);
  CHECK(first.notices[0].find("xx-not-a-voice") != std::string::npos);
  CHECK(second.notices.empty());
}

}  // namespace toon::talk
