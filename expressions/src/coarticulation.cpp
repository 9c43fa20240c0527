// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/expr/coarticulation.h"

#include <algorithm>
#include <vector>

#include "toon/expr/phoneme_visemes.h"

namespace toon::expr {
namespace {

using Weights = std::array<float, fap::kVisemeCount>;

struct Segment {
  double start, end;
  Weights weight{};
};

Weights shape(fap::Viseme v, float w) {
  Weights out{};
  out[static_cast<size_t>(v)] = w;
  out[0] += 1.0f - w;
  return out;
}

Weights rest() {
  return shape(fap::Viseme::sil, 1.0f);
}

}  // namespace

anim::VisemeTrack visemeTrack(std::span<const TimedPhoneme> phonemes, double end,
                              std::string_view language, const CoarticulationOptions& o) {
  anim::VisemeTrack track;
  if (phonemes.empty()) return track;
  // 1. Segments from one event to the next; holds extend the segment before them.
  std::vector<Segment> segs;
  std::vector<bool> is_pause;
  for (size_t i = 0; i < phonemes.size(); ++i) {
    const double s = phonemes[i].time;
    const double e = std::max(s, i + 1 < phonemes.size() ? phonemes[i + 1].time : end);
    const PhonemeViseme m = phonemeViseme(language, phonemes[i].name);
    if (m.kind == PhonemeKind::hold || (m.kind == PhonemeKind::pause && e - s <= 0)) {
      if (!segs.empty()) {
        segs.back().end = e;
      } else {
        segs.push_back({s, e, rest()});
        is_pause.push_back(true);
      }
      continue;
    }
    if (m.kind == PhonemeKind::pause) {
      segs.push_back({s, e, rest()});
      is_pause.push_back(true);
      continue;
    }
    double start = s;
    if (m.stop && !segs.empty()) {
      // The closure before the release: taken from the segment before, at most half of it.
      const double take = std::min(o.closure, 0.5 * (segs.back().end - segs.back().start));
      start = s - take;
      segs.back().end = start;
    }
    if (m.second != fap::Viseme::sil) {
      const double mid = start + static_cast<double>(m.split) * (e - start);
      segs.push_back({start, mid, shape(m.first, m.weight)});
      is_pause.push_back(false);
      segs.push_back({mid, e, shape(m.second, m.weight)});
      is_pause.push_back(false);
    } else {
      segs.push_back({start, e, shape(m.first, m.weight)});
      is_pause.push_back(false);
    }
  }
  // 2. Short pauses relax the shape before them; long ones rest.
  for (size_t i = 1; i < segs.size(); ++i) {
    if (!is_pause[i] || segs[i].end - segs[i].start >= o.short_pause || is_pause[i - 1]) continue;
    Weights w{};
    for (size_t v = 1; v < w.size(); ++v)
      w[v] = segs[i - 1].weight[v] * o.relaxed;
    w[0] = 1.0f;
    for (size_t v = 1; v < w.size(); ++v)
      w[0] -= w[v];
    segs[i].weight = w;
  }
  // 3. Keys: each segment holds its weights between transitions centred on its boundaries, half
  // as wide as the anticipation, never more than 45 % of either segment.
  auto half = [&](size_t boundary) {  // between segs[boundary - 1] and segs[boundary]
    double h = o.anticipation;
    if (boundary > 0) h = std::min(h, 0.45 * (segs[boundary - 1].end - segs[boundary - 1].start));
    if (boundary < segs.size()) h = std::min(h, 0.45 * (segs[boundary].end - segs[boundary].start));
    return std::max(h, 0.0);
  };
  track.keys.push_back({segs.front().start - o.anticipation, rest()});
  for (size_t i = 0; i < segs.size(); ++i) {
    const double a = segs[i].start + (i == 0 ? 0.0 : half(i));
    const double b = segs[i].end - half(i + 1);
    track.keys.push_back({a, segs[i].weight});
    if (b > a) track.keys.push_back({b, segs[i].weight});
  }
  track.keys.push_back({segs.back().end + o.anticipation, rest()});
  return track;
}

}  // namespace toon::expr
