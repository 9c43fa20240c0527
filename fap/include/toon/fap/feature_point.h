// The 84 MPEG-4 feature points (ISO/IEC 14496-2 Annex C): ids, descriptions, dense indices.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace toon::fap {

// A feature point id "group.index", e.g. 3.5 = centre of the left pupil. Groups run 2..11; group 0
// means "no feature point". Left and right are the face's own.
struct FeaturePointId {
  uint8_t group = 0;
  uint8_t index = 0;
  friend constexpr bool operator==(FeaturePointId, FeaturePointId) = default;
};

inline constexpr int kFeaturePointCount = 84;

// One row of the feature-point table.
struct FeaturePointInfo {
  FeaturePointId id;             // group.index
  std::string_view description;  // what the point is on the neutral face
};

// The 84 feature points in group order (2.1 … 2.14, 3.1 … 11.6); row i has dense index i.
std::span<const FeaturePointInfo, kFeaturePointCount> featurePointTable();

// Dense index 0..83 of a feature point, or nullopt where the id is not one of the 84.
std::optional<int> featurePointIndex(FeaturePointId id);

// The feature point with dense index 0..83 (asserts on a bad index).
FeaturePointId featurePointAt(int dense_index);

// Parses "3.5" into {3, 5}; nullopt where the text is not one of the 84 ids.
std::optional<FeaturePointId> featurePointByName(std::string_view name);

// "3.5" for {3, 5}.
std::string featurePointName(FeaturePointId id);

// True where a low-level FAP moves the point (46 of the 84); the others define the face's shape.
bool isFapDriven(FeaturePointId id);

// Positions of a face's feature points: 84 slots in dense order, x y z in model units
// (+X the face's left, +Y up, +Z forward out of the face), present[i] set where slot i is known.
struct FeaturePoints {
  std::array<std::array<float, 3>, kFeaturePointCount> position{};
  std::bitset<kFeaturePointCount> present;
};

}  // namespace toon::fap
