// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/feature_point.h"

#include <cassert>
#include <charconv>

#include "toon/fap/fap_table.h"

namespace toon::fap {
namespace {

// Descriptions from ../shared/reference/mpeg4-fba.md §4. Left and right are the face's own.
constexpr std::array<FeaturePointInfo, kFeaturePointCount> kTable = {{
    {{2, 1}, "Bottom of the chin"},
    {{2, 2}, "Middle point of inner upper lip contour"},
    {{2, 3}, "Middle point of inner lower lip contour"},
    {{2, 4}, "Left corner of inner lip contour"},
    {{2, 5}, "Right corner of inner lip contour"},
    {{2, 6}, "Midpoint between 2.2 and 2.4 in the inner upper lip contour"},
    {{2, 7}, "Midpoint between 2.2 and 2.5 in the inner upper lip contour"},
    {{2, 8}, "Midpoint between 2.3 and 2.4 in the inner lower lip contour"},
    {{2, 9}, "Midpoint between 2.3 and 2.5 in the inner lower lip contour"},
    {{2, 10}, "Chin boss"},
    {{2, 11}, "Chin left corner"},
    {{2, 12}, "Chin right corner"},
    {{2, 13}, "Left corner of jaw bone"},
    {{2, 14}, "Right corner of jaw bone"},
    {{3, 1}, "Center of upper inner left eyelid"},
    {{3, 2}, "Center of upper inner right eyelid"},
    {{3, 3}, "Center of lower inner left eyelid"},
    {{3, 4}, "Center of lower inner right eyelid"},
    {{3, 5}, "Center of the pupil of left eye"},
    {{3, 6}, "Center of the pupil of right eye"},
    {{3, 7}, "Left corner of left eye (outer corner)"},
    {{3, 8}, "Left corner of right eye (inner corner)"},
    {{3, 9}, "Center of lower outer left eyelid"},
    {{3, 10}, "Center of lower outer right eyelid"},
    {{3, 11}, "Right corner of left eye (inner corner)"},
    {{3, 12}, "Right corner of right eye (outer corner)"},
    {{3, 13}, "Center of upper outer left eyelid"},
    {{3, 14}, "Center of upper outer right eyelid"},
    {{4, 1}, "Right corner of left eyebrow (inner end)"},
    {{4, 2}, "Left corner of right eyebrow (inner end)"},
    {{4, 3}, "Uppermost point of the left eyebrow"},
    {{4, 4}, "Uppermost point of the right eyebrow"},
    {{4, 5}, "Left corner of left eyebrow (outer end)"},
    {{4, 6}, "Right corner of right eyebrow (outer end)"},
    {{5, 1}, "Center of the left cheek"},
    {{5, 2}, "Center of the right cheek"},
    {{5, 3}, "Left cheek bone"},
    {{5, 4}, "Right cheek bone"},
    {{6, 1}, "Tip of the tongue"},
    {{6, 2}, "Center of the tongue body"},
    {{6, 3}, "Left border of the tongue"},
    {{6, 4}, "Right border of the tongue"},
    {{7, 1}, "Top of spine (centre of head rotation)"},
    {{8, 1}, "Middle point of outer upper lip contour"},
    {{8, 2}, "Middle point of outer lower lip contour"},
    {{8, 3}, "Left corner of outer lip contour"},
    {{8, 4}, "Right corner of outer lip contour"},
    {{8, 5}, "Midpoint between 8.3 and 8.1 in outer upper lip contour"},
    {{8, 6}, "Midpoint between 8.4 and 8.1 in outer upper lip contour"},
    {{8, 7}, "Midpoint between 8.3 and 8.2 in outer lower lip contour"},
    {{8, 8}, "Midpoint between 8.4 and 8.2 in outer lower lip contour"},
    {{8, 9}, "Right high point of Cupid's bow"},
    {{8, 10}, "Left high point of Cupid's bow"},
    {{9, 1}, "Left nostril border"},
    {{9, 2}, "Right nostril border"},
    {{9, 3}, "Nose tip"},
    {{9, 4}, "Bottom right edge of nose"},
    {{9, 5}, "Bottom left edge of nose"},
    {{9, 6}, "Right upper edge of nose bone"},
    {{9, 7}, "Left upper edge of nose bone"},
    {{9, 8}, "Top of the upper teeth"},
    {{9, 9}, "Bottom of the lower teeth"},
    {{9, 10}, "Bottom of the upper teeth"},
    {{9, 11}, "Top of the lower teeth"},
    {{9, 12}, "Middle lower edge of nose bone (or nose bump)"},
    {{9, 13}, "Left lower edge of nose bone"},
    {{9, 14}, "Right lower edge of nose bone"},
    {{9, 15}, "Bottom middle edge of nose"},
    {{10, 1}, "Top of left ear"},
    {{10, 2}, "Top of right ear"},
    {{10, 3}, "Back of left ear"},
    {{10, 4}, "Back of right ear"},
    {{10, 5}, "Bottom of left ear lobe"},
    {{10, 6}, "Bottom of right ear lobe"},
    {{10, 7}, "Lower contact point between left lobe and face"},
    {{10, 8}, "Lower contact point between right lobe and face"},
    {{10, 9}, "Upper contact point between left ear and face"},
    {{10, 10}, "Upper contact point between right ear and face"},
    {{11, 1}, "Middle border between hair and forehead"},
    {{11, 2}, "Right border between hair and forehead"},
    {{11, 3}, "Left border between hair and forehead"},
    {{11, 4}, "Top of skull"},
    {{11, 5}, "Hair thickness over FP 11.4"},
    {{11, 6}, "Back of skull"},
}};

// Points per group 2..11 and the dense index of each group's first point.
constexpr std::array<int, 12> kGroupSize = {0, 0, 14, 14, 6, 4, 4, 1, 10, 15, 10, 6};

constexpr std::array<int, 13> groupOffsets() {
  std::array<int, 13> offset{};
  for (size_t g = 1; g < 13; ++g)
    offset[g] = offset[g - 1] + kGroupSize[g - 1];
  return offset;
}
constexpr std::array<int, 13> kGroupOffset = groupOffsets();
static_assert(kGroupOffset[12] == kFeaturePointCount, "group sizes must add up to 84");

constexpr bool tableIsDense() {
  for (int i = 0; i < kFeaturePointCount; ++i) {
    const FeaturePointId id = kTable[static_cast<size_t>(i)].id;
    if (id.group < 2 || id.group > 11) return false;
    if (kGroupOffset[id.group] + id.index - 1 != i) return false;
  }
  return true;
}
static_assert(tableIsDense(), "row i must hold the point with dense index i");

}  // namespace

std::span<const FeaturePointInfo, kFeaturePointCount> featurePointTable() {
  return kTable;
}

std::optional<int> featurePointIndex(FeaturePointId id) {
  if (id.group < 2 || id.group > 11) return std::nullopt;
  if (id.index < 1 || id.index > kGroupSize[id.group]) return std::nullopt;
  return kGroupOffset[id.group] + id.index - 1;
}

FeaturePointId featurePointAt(int dense_index) {
  assert(dense_index >= 0 && dense_index < kFeaturePointCount && "featurePointAt: bad index");
  return kTable[static_cast<size_t>(dense_index)].id;
}

std::optional<FeaturePointId> featurePointByName(std::string_view name) {
  const size_t dot = name.find('.');
  if (dot == std::string_view::npos) return std::nullopt;
  int group = 0;
  int index = 0;
  const char* begin = name.data();
  const char* mid = begin + dot;
  const char* end = begin + name.size();
  auto [p1, e1] = std::from_chars(begin, mid, group);
  if (e1 != std::errc() || p1 != mid || dot == 0) return std::nullopt;
  auto [p2, e2] = std::from_chars(mid + 1, end, index);
  if (e2 != std::errc() || p2 != end || mid + 1 == end) return std::nullopt;
  if (group < 0 || group > 255 || index < 0 || index > 255) return std::nullopt;
  const FeaturePointId id{static_cast<uint8_t>(group), static_cast<uint8_t>(index)};
  if (!featurePointIndex(id)) return std::nullopt;
  return id;
}

std::string featurePointName(FeaturePointId id) {
  return std::to_string(id.group) + "." + std::to_string(id.index);
}

bool isFapDriven(FeaturePointId id) {
  for (const FapInfo& row : fapTable()) {
    if (row.motion != Motion::high_level && (row.point == id || row.point2 == id)) return true;
  }
  return false;
}

}  // namespace toon::fap
