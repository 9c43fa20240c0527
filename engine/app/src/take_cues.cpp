// SPDX-License-Identifier: GPL-3.0-or-later
// Mouth cues of a take, as Rhubarb Lip Sync writes them.
#include <cmath>
#include <filesystem>
#include <vector>

#include "take_writers.h"
#include "toon/base/atomic_file.h"
#include "toon/lipsync/mouth_cues.h"

namespace toon::app {
namespace {

// Whether FAP index i moves the mouth: the jaw and inner lips (group 2), the outer lips (group 8).
bool isMouthFap(size_t i) {
  const int n = static_cast<int>(i) + 1;
  return (n >= fap::kGroupFirstFap[1] && n < fap::kGroupFirstFap[2]) ||
         (n >= fap::kGroupFirstFap[7] && n < fap::kGroupFirstFap[8]);
}

// The viseme a frame shows: FAP 1's heavier one where it is sent; otherwise the viseme set
// nearest to its mouth FAPs (sil for a mouth at rest, or where there are no sets).
fap::Viseme shownViseme(const fap::Frame& f, const fap::ExpressionSets* sets) {
  if (f.mask[0]) {
    const uint8_t v = f.viseme.blend * 2 >= fap::kBlendMax ? f.viseme.select1 : f.viseme.select2;
    return fap::visemeByNumber(v).value_or(fap::Viseme::sil);
  }
  bool rest = true;
  for (size_t i = 0; i < fap::kFapCount; ++i)
    rest = rest && (!isMouthFap(i) || f.values[i] == 0);
  if (rest || sets == nullptr) return fap::Viseme::sil;
  size_t best = 0;
  double best_distance = INFINITY;
  for (size_t v = 1; v < fap::kVisemeCount; ++v) {  // (a moving mouth is not silence)
    double d = 0;
    for (size_t i = 0; i < fap::kFapCount; ++i) {
      if (!isMouthFap(i)) continue;
      const double x = f.values[i] - sets->visemes[v].values[i];
      d += x * x;
    }
    if (d < best_distance) {
      best_distance = d;
      best = v;
    }
  }
  return static_cast<fap::Viseme>(best);
}

}  // namespace

base::Status writeCues(const Take& take, const std::string& path, TakeFormat format,
                       TakeResult& result) {
  // One sample per centisecond, as Rhubarb times its cues.
  const auto end_cs = static_cast<int64_t>(std::floor(take.duration * 100 + 1e-6));
  const fap::ExpressionSets* sets = take.scene != nullptr ? &take.scene->sets : nullptr;
  std::vector<lipsync::MouthShape> shapes;
  for (int64_t i = 0; i < end_cs; ++i) {
    shapes.push_back(
        lipsync::mouthShapeOf(shownViseme(take.sample(static_cast<double>(i) / 100.0), sets)));
  }
  const std::vector<lipsync::MouthCue> cues = lipsync::mouthCues(shapes);
  result.frames = static_cast<int64_t>(cues.size());
  std::string sound_name;
  if (take.sound != nullptr) {
    result.sound_beside = soundBeside(path);
    if (base::Status s = audio::writeWav(result.sound_beside, *take.sound); !s) return s;
    sound_name = std::filesystem::path(result.sound_beside).filename().string();
  }
  const std::string text = format == TakeFormat::cues_tsv
                               ? lipsync::mouthCuesTsv(cues, end_cs)
                               : lipsync::mouthCuesJson(cues, end_cs, sound_name);
  return base::writeFileAtomic(path, text);
}

}  // namespace toon::app
