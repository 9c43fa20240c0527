// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/fapu.h"

#include <cmath>
#include <string>

namespace toon::fap {

std::string_view fapuName(Fapu unit) {
  switch (unit) {
    case Fapu::none:
      return "na";
    case Fapu::irisd:
      return "IRISD";
    case Fapu::es:
      return "ES";
    case Fapu::ens:
      return "ENS";
    case Fapu::mns:
      return "MNS";
    case Fapu::mw:
      return "MW";
    case Fapu::au:
      return "AU";
  }
  return "na";
}

double unitSize(const FapUnits& units, Fapu unit) {
  switch (unit) {
    case Fapu::none:
      return 0.0;
    case Fapu::irisd:
      return units.irisd0 / kFapuDivisor;
    case Fapu::es:
      return units.es0 / kFapuDivisor;
    case Fapu::ens:
      return units.ens0 / kFapuDivisor;
    case Fapu::mns:
      return units.mns0 / kFapuDivisor;
    case Fapu::mw:
      return units.mw0 / kFapuDivisor;
    case Fapu::au:
      return kAngleUnit;
  }
  return 0.0;
}

base::Result<FapUnits> fapUnits(const FeaturePoints& points) {
  // The eight points the definitions use; the first missing one is named.
  constexpr std::array<FeaturePointId, 8> kNeeded = {
      {{3, 1}, {3, 3}, {3, 5}, {3, 6}, {9, 15}, {2, 2}, {8, 3}, {8, 4}}};
  for (FeaturePointId id : kNeeded) {
    if (!points.present[static_cast<size_t>(*featurePointIndex(id))]) {
      return base::plainError("feature point " + featurePointName(id) +
                              " is missing; FAPU need it");
    }
  }
  auto at = [&](uint8_t group, uint8_t index) -> const std::array<float, 3>& {
    return points.position[static_cast<size_t>(*featurePointIndex({group, index}))];
  };
  FapUnits u;
  u.irisd0 = static_cast<double>(at(3, 1)[1]) - static_cast<double>(at(3, 3)[1]);
  u.es0 = static_cast<double>(at(3, 5)[0]) - static_cast<double>(at(3, 6)[0]);
  u.ens0 = static_cast<double>(at(3, 5)[1]) - static_cast<double>(at(9, 15)[1]);
  u.mns0 = static_cast<double>(at(9, 15)[1]) - static_cast<double>(at(2, 2)[1]);
  u.mw0 = static_cast<double>(at(8, 3)[0]) - static_cast<double>(at(8, 4)[0]);
  const struct {
    double value;
    const char* what;
  } checks[] = {{u.irisd0, "IRISD0 = 3.1.y - 3.3.y (upper lid above lower lid)"},
                {u.es0, "ES0 = 3.5.x - 3.6.x (left pupil at +x of the right one)"},
                {u.ens0, "ENS0 = 3.5.y - 9.15.y (eyes above the nose)"},
                {u.mns0, "MNS0 = 9.15.y - 2.2.y (nose above the mouth)"},
                {u.mw0, "MW0 = 8.3.x - 8.4.x (left mouth corner at +x of the right one)"}};
  for (const auto& c : checks) {
    if (!(c.value > 0.0) || !std::isfinite(c.value)) {
      return base::plainError(std::string("FAPU distance ") + c.what + " is " +
                              std::to_string(c.value) + "; it must be positive");
    }
  }
  return u;
}

}  // namespace toon::fap
