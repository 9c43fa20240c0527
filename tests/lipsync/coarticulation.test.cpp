// The coarticulation stages, each alone: segments → closures before stops → pauses → transitions.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <vector>

#include "toon/lipsync/coarticulation.h"
#include "toon/lipsync/phoneme_visemes.h"

using namespace toon;
using lipsync::TimedPhoneme;

namespace {

size_t idx(fap::Viseme v) {
  return static_cast<size_t>(v);
}

// The viseme with most weight besides sil.
fap::Viseme heaviest(const lipsync::Weights& w) {
  size_t best = 1;
  for (size_t v = 2; v < w.size(); ++v)
    if (w[v] > w[best]) best = v;
  return static_cast<fap::Viseme>(best);
}

}  // namespace

TEST_CASE(
    "lipsync: segments run from event to event; holds extend, diphthongs split, pauses rest") {
  const std::vector<TimedPhoneme> ph{{"h", 0.0}, {"aI", 0.1}, {";", 0.3}, {"_", 0.4}};
  const lipsync::Timeline t = lipsync::phonemeSegments(ph, 0.6, "en");
  REQUIRE(t.size() == 4);  // h, aI's two halves (the hold extends the second), the pause
  CHECK(t[0].start == 0.0);
  CHECK(t[0].end == doctest::Approx(0.1));
  const lipsync::PhonemeViseme ai = lipsync::phonemeViseme("en", "aI");
  CHECK(t[1].end == doctest::Approx(0.1 + static_cast<double>(ai.split) * 0.2));
  CHECK(heaviest(t[1].weight) == ai.first);
  CHECK(heaviest(t[2].weight) == ai.second);
  CHECK(t[2].end == doctest::Approx(0.4));  // the hold's time belongs to the shape before it
  CHECK(t[3].pause);
  CHECK(t[3].weight[0] == 1.0f);
  CHECK(t[3].end == doctest::Approx(0.6));
  for (const lipsync::Segment& s : t) {
    float sum = 0;
    for (float w : s.weight)
      sum += w;
    CHECK(sum == doctest::Approx(1.0f));
  }
}

TEST_CASE("lipsync: a stop's closure moves before its event, taken from the segment before") {
  lipsync::CoarticulationOptions o;
  const std::vector<TimedPhoneme> ph{{"a", 0.0}, {"p", 0.2}, {"a", 0.3}, {"b", 0.32}};
  lipsync::Timeline t = lipsync::phonemeSegments(ph, 0.5, "en");
  REQUIRE(t.size() == 4);
  REQUIRE(t[1].stop);
  t = lipsync::closuresBeforeStops(std::move(t), o);
  CHECK(t[1].start == doctest::Approx(0.2 - o.closure));  // the full closure: 'a' was long
  CHECK(t[0].end == doctest::Approx(t[1].start));
  // Before a short segment, at most half of it.
  CHECK(t[3].start == doctest::Approx(0.32 - 0.5 * 0.02));
  CHECK(t[2].end == doctest::Approx(t[3].start));
  CHECK(t[2].start == doctest::Approx(0.3));
}

TEST_CASE("lipsync: the pause rule — short pauses after a shape relax it, others rest") {
  lipsync::CoarticulationOptions o;
  lipsync::Segment shape;
  shape.weight[idx(fap::Viseme::aa)] = 1.0f;
  const lipsync::Weights relaxed = lipsync::pauseWeights(&shape, 0.05, o);
  CHECK(relaxed[idx(fap::Viseme::aa)] == doctest::Approx(o.relaxed));
  CHECK(relaxed[0] == doctest::Approx(1.0f - o.relaxed));
  CHECK(lipsync::pauseWeights(&shape, o.short_pause + 0.01, o)[0] == 1.0f);  // long: rest
  CHECK(lipsync::pauseWeights(nullptr, 0.05, o)[0] == 1.0f);                 // at the start
  lipsync::Segment pause;
  pause.pause = true;
  pause.weight[0] = 1.0f;
  CHECK(lipsync::pauseWeights(&pause, 0.05, o)[0] == 1.0f);  // after a pause
}

TEST_CASE("lipsync: transitions hold each segment between boundaries and rest at both ends") {
  lipsync::CoarticulationOptions o;
  const std::vector<TimedPhoneme> ph{{"m", 0.0}, {"a", 0.2}, {"u:", 0.4}};
  const lipsync::Timeline t = lipsync::phonemeSegments(ph, 0.6, "en");
  const fap::VisemeTrack track = lipsync::transitions(t, o);
  REQUIRE(track.keys.size() == 2 + 2 * t.size());
  CHECK(track.keys.front().time == doctest::Approx(-o.anticipation));
  CHECK(track.keys.back().time == doctest::Approx(0.6 + o.anticipation));
  CHECK(track.keys.front().weight[0] == 1.0f);
  CHECK(track.keys.back().weight[0] == 1.0f);
  // The second segment holds from half an anticipation after its start to as much before its end.
  CHECK(track.keys[3].time == doctest::Approx(0.2 + o.anticipation));
  CHECK(track.keys[4].time == doctest::Approx(0.4 - o.anticipation));
  for (size_t k = 1; k < track.keys.size(); ++k)
    CHECK(track.keys[k].time >= track.keys[k - 1].time);
  CHECK(lipsync::transitions({}, o).keys.empty());
}

TEST_CASE("lipsync: visemeTrack is the four stages in order") {
  lipsync::CoarticulationOptions o;
  const std::vector<TimedPhoneme> ph{{"h", 0.0},  {"@", 0.08}, {"l", 0.15}, {"oU", 0.22},
                                     {"_", 0.45}, {"p", 0.52}, {"a", 0.6}};
  const fap::VisemeTrack whole = lipsync::visemeTrack(ph, 0.9, "en-us", o);
  const fap::VisemeTrack chained = lipsync::transitions(
      lipsync::relaxedPauses(
          lipsync::closuresBeforeStops(lipsync::phonemeSegments(ph, 0.9, "en-us"), o), o),
      o);
  REQUIRE(whole.keys.size() == chained.keys.size());
  for (size_t k = 0; k < whole.keys.size(); ++k) {
    CHECK(whole.keys[k].time == chained.keys[k].time);
    CHECK(whole.keys[k].weight == chained.keys[k].weight);
  }
}
