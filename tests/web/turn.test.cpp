// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/web/turn.h"

#include <doctest/doctest.h>

#include <cmath>

#include "toon/web/protocol.h"

namespace toon::web {
namespace {

struct Streamed {
  std::vector<std::string> texts;
  std::vector<int16_t> pcm;
  std::vector<std::array<int32_t, fap::kFapCount>> frames;
  bool in_order = true;
};

TalkSetup& shared() {
  static TalkSetup* s = [] {
    auto* out = new TalkSetup();
    auto sets = fap::readExpressionSets(TOON_SOURCE_DIR "/expressions/sets/pip");
    REQUIRE_MESSAGE(sets, sets.error().text());
    out->sets = sets.value();
    dialog::Options o;
    o.seed = 1;
    std::vector<std::string> notices;
    auto bot = talk::loadBot(TOON_SOURCE_DIR "/engine/dialog/bots/toon", o, notices);
    REQUIRE_MESSAGE(bot, bot.error().text());
    out->bot = bot.value();
    return out;
  }();
  return *s;
}

Session openConversation(const TalkSetup& setup) {
  auto s = openSession(setup);
  REQUIRE_MESSAGE(s, s.error().text());
  return std::move(s.value());
}

Send collector(Streamed& s) {
  return [&s, previous = std::array<int32_t, fap::kFapCount>{}](
             int opcode, std::span<const uint8_t> bytes) mutable {
    if (opcode == 1) {
      s.texts.emplace_back(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      return true;
    }
    std::string error;
    const std::optional<Decoded> d = decode(bytes, previous, error);
    REQUIRE_MESSAGE(d, error);
    if (d->kind == Kind::audio) {
      s.in_order = s.in_order && d->first == s.pcm.size();
      s.pcm.insert(s.pcm.end(), d->pcm.begin(), d->pcm.end());
    } else {
      s.in_order = s.in_order && d->first == s.frames.size();
      s.frames.insert(s.frames.end(), d->frames.begin(), d->frames.end());
    }
    return true;
  };
}

}  // namespace

TEST_CASE("web turn: streamed, the reply, its audio and frames arrive whole, in order") {
  TalkSetup& s = shared();
  Session c = openConversation(s);
  Streamed got;
  const TurnFigures f = streamTurn(s, c, "hello", collector(got));
  REQUIRE(f.delivered);
  REQUIRE(got.texts.size() >= 2);
  CHECK(got.texts.front().find("\"type\":\"reply\",\"turn\":1") != std::string::npos);
  CHECK(got.texts.back().find("\"type\":\"end\",\"turn\":1") != std::string::npos);
  CHECK(got.in_order);
  CHECK(static_cast<double>(got.pcm.size()) / 22050 == doctest::Approx(f.seconds));
  CHECK(static_cast<int64_t>(got.frames.size()) == f.frames);
  CHECK(f.frames == static_cast<int64_t>(std::ceil((f.seconds + kTailSeconds) * 25 - 1e-9)));
  CHECK(f.first_fap_ms <= f.first_audio_ms + 1000 * f.seconds);
}

TEST_CASE("web turn: the frames streamed while espeak-ng speaks are the whole turn's frames") {
  // Each frame was sent once the phonemes around it were known; the animator ends the turn with
  // the whole utterance's track (as chat makes it): sampled again, it gives the same frames.
  TalkSetup& s = shared();
  Session c = openConversation(s);
  for (const char* line : {"what is a viseme?", "tell me a joke", "my name is Ada"}) {
    Streamed got;
    const TurnFigures f = streamTurn(s, c, line, collector(got));
    REQUIRE(f.delivered);
    size_t same = 0;
    int32_t worst = 0;
    for (size_t k = 0; k < got.frames.size(); ++k) {
      const auto whole =
          quantised(anim::frameAt(c.animator, f.clock_start + static_cast<double>(k) / s.fps));
      int32_t diff = 0;
      for (size_t i = 0; i < fap::kFapCount; ++i)
        diff = std::max(diff, std::abs(whole[i] - got.frames[k][i]));
      same += diff == 0 ? 1 : 0;
      if (diff != 0) {
        for (size_t i = 0; i < fap::kFapCount; ++i)
          if (whole[i] != got.frames[k][i])
            MESSAGE("frame " << k << " of " << got.frames.size() << " FAP " << i + 1
                             << ": streamed " << got.frames[k][i] << ", whole " << whole[i]
                             << "; speech " << f.seconds << " s; " << got.texts.front());
      }
      worst = std::max(worst, diff);
    }
    INFO(std::string(line) << ": " << same << " of " << got.frames.size()
                           << " frames the same, worst " << worst << " steps");
    CHECK(same == got.frames.size());
  }
}

TEST_CASE("web turn: each conversation keeps its own predicates") {
  TalkSetup& s = shared();
  Session a = openConversation(s), b = openConversation(s);
  Streamed x, y;
  streamTurn(s, a, "my name is Ada", collector(x));
  streamTurn(s, b, "my name is Bob", collector(y));
  Streamed xa, yb;
  streamTurn(s, a, "what is my name?", collector(xa));
  streamTurn(s, b, "what is my name?", collector(yb));
  CHECK(xa.texts.front().find("Ada") != std::string::npos);
  CHECK(yb.texts.front().find("Bob") != std::string::npos);
  CHECK(xa.texts.front().find("Bob") == std::string::npos);
}

TEST_CASE("web turn: a connection that goes away stops the turn") {
  TalkSetup& s = shared();
  Session c = openConversation(s);
  int sent = 0;
  const TurnFigures f = streamTurn(s, c, "what is a viseme?",
                                   [&sent](int, std::span<const uint8_t>) { return ++sent < 3; });
  CHECK_FALSE(f.delivered);
  CHECK(sent == 3);
}

TEST_CASE("web turn: a reply's speech stops at the limit") {
  TalkSetup& s = shared();
  const double before = s.turn.speech_seconds;
  s.turn.speech_seconds = 0.5;
  Session c = openConversation(s);
  Streamed got;
  const TurnFigures f = streamTurn(s, c, "what is a viseme?", collector(got));
  s.turn.speech_seconds = before;
  CHECK(f.delivered);
  CHECK(f.seconds <= 0.5);
  CHECK(got.pcm.size() <= 11025);
}

}  // namespace toon::web
