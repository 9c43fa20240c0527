// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/lipsync/coarticulation.h"

#include <algorithm>

#include "toon/lipsync/phoneme_visemes.h"

namespace toon::lipsync {
namespace {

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

Timeline phonemeSegments(std::span<const TimedPhoneme> phonemes, double end,
                         std::string_view language) {
  Timeline segs;
  for (size_t i = 0; i < phonemes.size(); ++i) {
    const double s = phonemes[i].time;
    const double e = std::max(s, i + 1 < phonemes.size() ? phonemes[i + 1].time : end);
    const PhonemeViseme m = phonemeViseme(language, phonemes[i].name);
    if (m.kind == PhonemeKind::hold || (m.kind == PhonemeKind::pause && e - s <= 0)) {
      if (!segs.empty()) {
        segs.back().end = e;
      } else {
        segs.push_back({s, e, rest(), true, false});
      }
      continue;
    }
    if (m.kind == PhonemeKind::pause) {
      segs.push_back({s, e, rest(), true, false});
      continue;
    }
    if (m.second != fap::Viseme::sil) {
      const double mid = s + static_cast<double>(m.split) * (e - s);
      segs.push_back({s, mid, shape(m.first, m.weight), false, m.stop});
      segs.push_back({mid, e, shape(m.second, m.weight), false, false});
    } else {
      segs.push_back({s, e, shape(m.first, m.weight), false, m.stop});
    }
  }
  return segs;
}

Timeline closuresBeforeStops(Timeline segs, const CoarticulationOptions& o) {
  for (size_t i = 1; i < segs.size(); ++i) {
    if (!segs[i].stop) continue;
    Segment& before = segs[i - 1];
    const double take = std::min(o.closure, 0.5 * (before.end - before.start));
    segs[i].start -= take;
    before.end = segs[i].start;
  }
  return segs;
}

Weights pauseWeights(const Segment* previous, double duration, const CoarticulationOptions& o) {
  if (previous == nullptr || previous->pause || duration >= o.short_pause) return rest();
  Weights w{};
  for (size_t v = 1; v < w.size(); ++v)
    w[v] = previous->weight[v] * o.relaxed;
  w[0] = 1.0f;
  for (size_t v = 1; v < w.size(); ++v)
    w[0] -= w[v];
  return w;
}

Timeline relaxedPauses(Timeline segs, const CoarticulationOptions& o) {
  for (size_t i = 0; i < segs.size(); ++i) {
    if (!segs[i].pause) continue;
    segs[i].weight = pauseWeights(i == 0 ? nullptr : &segs[i - 1], segs[i].end - segs[i].start, o);
  }
  return segs;
}

fap::VisemeTrack transitions(const Timeline& segs, const CoarticulationOptions& o) {
  fap::VisemeTrack track;
  if (segs.empty()) return track;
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

fap::VisemeTrack visemeTrack(std::span<const TimedPhoneme> phonemes, double end,
                             std::string_view language, const CoarticulationOptions& o) {
  Timeline t = phonemeSegments(phonemes, end, language);
  t = closuresBeforeStops(std::move(t), o);
  t = relaxedPauses(std::move(t), o);
  return transitions(t, o);
}

}  // namespace toon::lipsync
