// Face animation parameter units (FAPU): the face-relative scales FAP values are counted in.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string_view>

#include "toon/base/result.h"
#include "toon/fap/feature_point.h"

namespace toon::fap {

// The unit a FAP is counted in. Each distance unit is 1/1024 of a distance on the neutral face.
enum class Fapu : uint8_t {
  none,   // high-level FAPs (viseme, expression) have no unit
  irisd,  // IRISD = IRISD0 / 1024, IRISD0 = iris diameter = 3.1.y − 3.3.y (upper to lower lid)
  es,     // ES = ES0 / 1024, ES0 = eye separation = 3.5.x − 3.6.x (pupil to pupil)
  ens,    // ENS = ENS0 / 1024, ENS0 = eye–nose separation = 3.5.y − 9.15.y
  mns,    // MNS = MNS0 / 1024, MNS0 = mouth–nose separation = 9.15.y − 2.2.y
  mw,     // MW = MW0 / 1024, MW0 = mouth width = 8.3.x − 8.4.x
  au,     // AU = 1e-5 rad, the angle unit
};

// "IRISD", "ES", "ENS", "MNS", "MW", "AU" or "na".
std::string_view fapuName(Fapu unit);

inline constexpr double kAngleUnit = 1e-5;  // radians per AU
inline constexpr double kFapuDivisor = 1024.0;

// The five neutral-face distances a face's FAPU come from, in model units.
struct FapUnits {
  double irisd0 = 0;  // iris diameter
  double es0 = 0;     // eye separation
  double ens0 = 0;    // eye–nose separation
  double mns0 = 0;    // mouth–nose separation
  double mw0 = 0;     // mouth width
};

// The size of one unit: distance / 1024 in model units, or 1e-5 (radians) for AU, 0 for none.
double unitSize(const FapUnits& units, Fapu unit);

// Measures the FAPU distances from feature points 3.1, 3.3, 3.5, 3.6, 9.15, 2.2, 8.3, 8.4 with the
// standard's definitions (y or x components). Fails naming the missing point, or the distance that
// is not positive (a face upside down or mirrored).
base::Result<FapUnits> fapUnits(const FeaturePoints& points);

}  // namespace toon::fap
