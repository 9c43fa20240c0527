// espeak-ng synthesis, the phoneme → viseme table and coarticulation.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "toon/anim/layers.h"
#include "toon/fap/expression_sets.h"
#include "toon/lipsync/coarticulation.h"
#include "toon/lipsync/phoneme_visemes.h"
#include "toon/speech/synthesizer.h"

using namespace toon;

namespace {

speech::Utterance say(std::string_view text, const std::string& voice = "en-us") {
  speech::VoiceOptions o;
  o.voice = voice;
  auto u = speech::synthesize(text, o);
  REQUIRE_MESSAGE(u.ok(), (u.ok() ? "" : u.error().text()));
  return std::move(u.value());
}

std::vector<lipsync::TimedPhoneme> timed(const speech::Utterance& u) {
  std::vector<lipsync::TimedPhoneme> out;
  for (const speech::PhonemeEvent& p : u.phonemes)
    out.push_back({p.name, static_cast<double>(p.sample) / u.sample_rate});
  return out;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

float weightAt(const fap::VisemeTrack& track, fap::Viseme v, double t) {
  anim::VisemeSets unit{};
  fap::setValue(unit[static_cast<size_t>(v)], fap::Fap::open_jaw, 1000);
  return static_cast<float>(fap::value(anim::speechFrame(track, unit, t), fap::Fap::open_jaw)) /
         1000.0f;
}

}  // namespace

TEST_CASE("speech: phoneme events are in order and inside the audio, across voices") {
  for (const char* voice : {"en-us", "en", "de", "fr", "es", "it"}) {
    INFO(voice);
    const speech::Utterance u = say("One, two, three. Hello world, how are you today?", voice);
    CHECK(u.sample_rate == 22050);
    CHECK(u.seconds() > 1.0);
    REQUIRE(u.phonemes.size() > 10);
    for (size_t i = 0; i < u.phonemes.size(); ++i) {
      CHECK(u.phonemes[i].sample >= 0);
      CHECK(u.phonemes[i].sample < static_cast<int64_t>(u.pcm.size()));
      if (i > 0) CHECK(u.phonemes[i].sample >= u.phonemes[i - 1].sample);
    }
  }
}

TEST_CASE("speech: a voice that is not installed falls back with a notice") {
  const speech::Utterance u = say("hello", "xx-nowhere");
  CHECK(u.notice.find("xx-nowhere") != std::string::npos);
  CHECK(u.language.rfind("en", 0) == 0);
  CHECK_FALSE(u.pcm.empty());
}

TEST_CASE("phonemeViseme: every phoneme espeak-ng speaks in en, en-us, de, fr, es, it maps") {
  const std::string dir = std::string(TOON_TEST_DATA_DIR) + "/speech/";
  for (const char* voice : {"en", "en-us", "de", "fr", "es", "it"}) {
    const std::string lang = std::string(voice).substr(0, 2);
    const std::string text = readText(dir + lang + ".txt");
    REQUIRE(text.size() > 10000);
    const speech::Utterance u = say(text, voice);
    std::set<std::string> names, unmapped;
    for (const speech::PhonemeEvent& p : u.phonemes) {
      names.insert(p.name);
      if (lipsync::phonemeViseme(u.language, p.name).fallback) unmapped.insert(p.name);
    }
    std::string list;
    for (const std::string& n : unmapped)
      list += n + " ";
    INFO(voice << ": " << names.size() << " distinct phonemes; unmapped: " << list);
    CHECK(names.size() > 30);
    CHECK(unmapped.empty());
  }
}

TEST_CASE("phonemeViseme: stress marks, diphthongs, pauses, holds and the fallback") {
  CHECK(lipsync::stripStress("'aI") == "aI");
  CHECK(lipsync::stripStress(",@") == "@");
  CHECK(lipsync::stripStress("\xCB\x88"
                             "a") == "a");
  const lipsync::PhonemeViseme ai = lipsync::phonemeViseme("en-us", "'aI");
  CHECK(ai.first == fap::Viseme::aa);
  CHECK(ai.second == fap::Viseme::ih);
  CHECK(lipsync::phonemeViseme("en", "0").first == fap::Viseme::oh);
  CHECK(lipsync::phonemeViseme("en-us", "0").first == fap::Viseme::aa);
  CHECK(lipsync::phonemeViseme("en", "_:").kind == lipsync::PhonemeKind::pause);
  CHECK(lipsync::phonemeViseme("en", ";").kind == lipsync::PhonemeKind::hold);
  CHECK(lipsync::phonemeViseme("de", "(en)").kind == lipsync::PhonemeKind::hold);
  CHECK(lipsync::phonemeViseme("en", "p").stop);
  const lipsync::PhonemeViseme guessed = lipsync::phonemeViseme("ru", "o7");
  CHECK(guessed.fallback);
  CHECK(guessed.first == fap::Viseme::oh);
}

TEST_CASE("coarticulation: \"mama papa\" closes the lips at every m and p") {
  const speech::Utterance u = say("mama papa");
  const std::vector<lipsync::TimedPhoneme> ph = timed(u);
  const fap::VisemeTrack track = lipsync::visemeTrack(ph, u.seconds(), u.language);
  auto sets = fap::readExpressionSets(std::string(TOON_SOURCE_DIR) + "/expressions/sets/generic");
  REQUIRE(sets.ok());
  int bilabials = 0;
  for (size_t i = 0; i < ph.size(); ++i) {
    if (ph[i].name != "m" && ph[i].name != "p") continue;
    ++bilabials;
    INFO(ph[i].name << " at " << ph[i].time);
    // Somewhere from its closure to its next phoneme the lips are shut: PP holds the mouth alone.
    const double from = ph[i].time - 0.05, to = i + 1 < ph.size() ? ph[i + 1].time : u.seconds();
    float best = 0;
    double when = from;
    for (double t = from; t <= to; t += 0.002) {
      const float w = weightAt(track, fap::Viseme::PP, t);
      if (w > best) {
        best = w;
        when = t;
      }
    }
    CHECK(best > 0.99f);
    const fap::Frame f = anim::speechFrame(track, sets.value().visemes, when);
    CHECK(fap::value(f, fap::Fap::open_jaw) <= 2);
    CHECK(fap::value(f, fap::Fap::lower_t_midlip) > 0);  // the top lip comes down…
    CHECK(fap::value(f, fap::Fap::raise_b_midlip) > 0);  // …and the bottom one up
    // A released p closes before its event: the lips are shut before the burst.
    if (ph[i].name == "p") CHECK(weightAt(track, fap::Viseme::PP, ph[i].time - 0.01) > 0.5f);
  }
  CHECK(bilabials == 4);
}

TEST_CASE("coarticulation: silence leaves the mouth at rest, and short pauses relax it") {
  const std::vector<lipsync::TimedPhoneme> ph = {{"_", 0.0}, {"a", 0.1},  {"_:", 0.3}, {"a", 1.0},
                                                 {"_", 1.2}, {"a", 1.26}, {"_:", 1.5}};
  const fap::VisemeTrack track = lipsync::visemeTrack(ph, 2.0, "en-us");
  // the long pause rests the mouth; so do the start and the end
  CHECK(weightAt(track, fap::Viseme::aa, 0.65) == 0.0f);
  CHECK(weightAt(track, fap::Viseme::aa, 0.02) == 0.0f);
  CHECK(weightAt(track, fap::Viseme::aa, 1.9) == 0.0f);
  // the vowels are reached, and a 60 ms pause only relaxes the shape before it
  CHECK(weightAt(track, fap::Viseme::aa, 0.2) == doctest::Approx(1.0));
  const float relaxed = weightAt(track, fap::Viseme::aa, 1.23);
  CHECK(relaxed > 0.2f);
  CHECK(relaxed < 0.9f);
  // weights of every key add up to one
  for (const fap::VisemeKey& k : track.keys) {
    float sum = 0;
    for (float w : k.weight)
      sum += w;
    CHECK(sum == doctest::Approx(1.0f));
  }
}

TEST_CASE("coarticulation: a shape starts before its sound (anticipation) and is half-way at it") {
  const std::vector<lipsync::TimedPhoneme> ph = {{"_", 0.0}, {"m", 0.3}, {"u:", 0.45}, {"_:", 0.7}};
  const fap::VisemeTrack track = lipsync::visemeTrack(ph, 1.2, "en-us");
  CHECK(weightAt(track, fap::Viseme::ou, 0.45 - 0.02) > 0.0f);
  CHECK(weightAt(track, fap::Viseme::ou, 0.45) == doctest::Approx(0.5f).epsilon(0.02));
  CHECK(lipsync::visemeTrack({}, 1.0, "en").keys.empty());
}
