// The 68 MPEG-4 facial animation parameters (ISO/IEC 14496-2 Annex C, table C-1) as data.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Axes are the face's own: +X toward the face's left, +Y up, +Z forward out of the face. "Left" and
// "right" in names are the face's left and right.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "toon/fap/fapu.h"
#include "toon/fap/feature_point.h"

namespace toon::fap {

inline constexpr int kFapCount = 68;

// FAP numbers as in the standard; names are the standard's names.
enum class Fap : uint8_t {
  viseme = 1,               // high-level: blend of two visemes (see viseme.h)
  expression = 2,           // high-level: blend of two expressions (see expression.h)
  open_jaw = 3,             // vertical jaw displacement, down (MNS, unidirectional), FP 2.1
  lower_t_midlip = 4,       // top middle inner lip, down (MNS), FP 2.2
  raise_b_midlip = 5,       // bottom middle inner lip, up (MNS), FP 2.3
  stretch_l_cornerlip = 6,  // left inner lip corner, toward the left (MW), FP 2.4
  stretch_r_cornerlip = 7,  // right inner lip corner, toward the right (MW), FP 2.5
  lower_t_lip_lm = 8,       // top inner lip between left corner and middle, down (MNS), FP 2.6
  lower_t_lip_rm = 9,       // top inner lip between right corner and middle, down (MNS), FP 2.7
  raise_b_lip_lm = 10,      // bottom inner lip between left corner and middle, up (MNS), FP 2.8
  raise_b_lip_rm = 11,      // bottom inner lip between right corner and middle, up (MNS), FP 2.9
  raise_l_cornerlip = 12,   // left inner lip corner, up (MNS), FP 2.4
  raise_r_cornerlip = 13,   // right inner lip corner, up (MNS), FP 2.5
  thrust_jaw = 14,          // jaw depth, forward (MNS, unidirectional), FP 2.1
  shift_jaw = 15,           // jaw side to side, toward the right (MW), FP 2.1
  push_b_lip = 16,          // bottom middle lip depth, forward (MNS), FP 2.3
  push_t_lip = 17,          // top middle lip depth, forward (MNS), FP 2.2
  depress_chin = 18,        // chin compressed upward, as in sadness (MNS), FP 2.10
  close_t_l_eyelid = 19,    // top left eyelid, down (IRISD), FP 3.1
  close_t_r_eyelid = 20,    // top right eyelid, down (IRISD), FP 3.2
  close_b_l_eyelid = 21,    // bottom left eyelid, up (IRISD), FP 3.3
  close_b_r_eyelid = 22,    // bottom right eyelid, up (IRISD), FP 3.4
  yaw_l_eyeball = 23,       // left eyeball turns toward the left (AU), about FP 3.5
  yaw_r_eyeball = 24,       // right eyeball turns toward the left (AU), about FP 3.6
  pitch_l_eyeball = 25,     // left eyeball turns down (AU), about FP 3.5
  pitch_r_eyeball = 26,     // right eyeball turns down (AU), about FP 3.6
  thrust_l_eyeball = 27,    // left eyeball depth, forward (ES), FP 3.5
  thrust_r_eyeball = 28,    // right eyeball depth, forward (ES), FP 3.6
  dilate_l_pupil = 29,      // left pupil grows (IRISD), FP 3.5
  dilate_r_pupil = 30,      // right pupil grows (IRISD), FP 3.6
  raise_l_i_eyebrow = 31,   // left inner eyebrow, up (ENS), FP 4.1
  raise_r_i_eyebrow = 32,   // right inner eyebrow, up (ENS), FP 4.2
  raise_l_m_eyebrow = 33,   // left middle eyebrow, up (ENS), FP 4.3
  raise_r_m_eyebrow = 34,   // right middle eyebrow, up (ENS), FP 4.4
  raise_l_o_eyebrow = 35,   // left outer eyebrow, up (ENS), FP 4.5
  raise_r_o_eyebrow = 36,   // right outer eyebrow, up (ENS), FP 4.6
  squeeze_l_eyebrow = 37,   // left eyebrow, horizontally toward the right (ES), FP 4.1
  squeeze_r_eyebrow = 38,   // right eyebrow, horizontally toward the left (ES), FP 4.2
  puff_l_cheek = 39,        // left cheek, horizontally toward the left (ES), FP 5.1
  puff_r_cheek = 40,        // right cheek, horizontally toward the right (ES), FP 5.2
  lift_l_cheek = 41,        // left cheek, up (ENS, unidirectional), FP 5.3
  lift_r_cheek = 42,        // right cheek, up (ENS, unidirectional), FP 5.4
  shift_tongue_tip = 43,    // tongue tip, horizontally toward the right (MW), FP 6.1
  raise_tongue_tip = 44,    // tongue tip, up (MNS), FP 6.1
  thrust_tongue_tip = 45,   // tongue tip depth, forward (MW), FP 6.1
  raise_tongue = 46,        // tongue body, up (MNS), FP 6.2
  tongue_roll = 47,       // tongue rolls into a U, concave upward (AU, unidirectional), FP 6.3 6.4
  head_pitch = 48,        // head turns down about the top of the spine (AU), FP 7.1
  head_yaw = 49,          // head turns toward the left about the top of the spine (AU), FP 7.1
  head_roll = 50,         // head tilts toward the right about the top of the spine (AU), FP 7.1
  lower_t_midlip_o = 51,  // top middle outer lip, down (MNS), FP 8.1
  raise_b_midlip_o = 52,  // bottom middle outer lip, up (MNS), FP 8.2
  stretch_l_cornerlip_o = 53,  // left outer lip corner, toward the left (MW), FP 8.3
  stretch_r_cornerlip_o = 54,  // right outer lip corner, toward the right (MW), FP 8.4
  lower_t_lip_lm_o = 55,       // top outer lip between left corner and middle, down (MNS), FP 8.5
  lower_t_lip_rm_o = 56,       // top outer lip between right corner and middle, down (MNS), FP 8.6
  raise_b_lip_lm_o = 57,       // bottom outer lip between left corner and middle, up (MNS), FP 8.7
  raise_b_lip_rm_o = 58,       // bottom outer lip between right corner and middle, up (MNS), FP 8.8
  raise_l_cornerlip_o = 59,    // left outer lip corner, up (MNS), FP 8.3
  raise_r_cornerlip_o = 60,    // right outer lip corner, up (MNS), FP 8.4
  stretch_l_nose = 61,         // left side of the nose, toward the left (ENS), FP 9.1
  stretch_r_nose = 62,         // right side of the nose, toward the right (ENS), FP 9.2
  raise_nose = 63,             // nose tip, up (ENS), FP 9.3
  bend_nose = 64,              // nose tip, horizontally toward the right (ENS), FP 9.3
  raise_l_ear = 65,            // left ear, up (ENS), FP 10.1
  raise_r_ear = 66,            // right ear, up (ENS), FP 10.2
  pull_l_ear = 67,             // left ear, horizontally toward the left (ENS), FP 10.3
  pull_r_ear = 68,             // right ear, horizontally toward the right (ENS), FP 10.4
};

// How a FAP moves the face.
enum class Motion : uint8_t {
  high_level,   // FAP 1 and 2: select stored visemes or expressions
  translation,  // moves its feature point along `axis` by value × FAPU
  rotation,     // turns an object by value × AU radians about `axis` through a pivot point
  dilation,     // scales the pupil by value × IRISD
  tongue_roll,  // lifts the tongue's borders (FP 6.3, 6.4) by an angle of value × AU
};

// Unidirectional FAPs move only in their positive direction (negative values move nothing);
// bidirectional ones move both ways.
enum class Direction : uint8_t { none, unidirectional, bidirectional };

// One row of table C-1.
struct FapInfo {
  Fap fap;                       // the FAP number 1..68
  std::string_view name;         // the standard's name, e.g. "open_jaw"
  std::string_view description;  // what moves
  Fapu unit;                     // the unit values are counted in
  Direction direction;           // uni- or bidirectional
  std::string_view positive;     // the direction of positive motion in words ("down", "left", …)
  uint8_t group;                 // FAP group 1..10
  FeaturePointId point;          // the feature point moved ({0,0} for the high-level FAPs)
  FeaturePointId point2;         // a second point (tongue_roll moves 6.3 and 6.4), else {0,0}
  uint16_t quant_step;           // quantiser step of the reference coder
  Motion motion;                 // translation, rotation, …
  std::array<float, 3> axis;     // unit direction of positive translation, or rotation axis
  int32_t limit;                 // |value| above this is rejected by readers as corrupt input
};

// Rows for FAPs 1..68, row i describing FAP i + 1.
std::span<const FapInfo, kFapCount> fapTable();

// The row of a FAP.
const FapInfo& fapInfo(Fap fap);

// The FAP with number 1..68, or nullopt.
std::optional<Fap> fapByNumber(int number);

// The FAP with this standard name (e.g. "open_jaw"), or nullopt.
std::optional<Fap> fapByName(std::string_view name);

// Index of a FAP in a 68-slot array: FAP number − 1.
constexpr int fapIndex(Fap fap) {
  return static_cast<int>(fap) - 1;
}

// The number of groups and the FAP numbers each spans: group g holds FAPs
// kGroupFirstFap[g-1] .. kGroupFirstFap[g]-1.
inline constexpr int kFapGroupCount = 10;
inline constexpr std::array<int, kFapGroupCount + 1> kGroupFirstFap = {1,  3,  19, 31, 39, 43,
                                                                       48, 51, 61, 65, 69};

// Readers reject translation values beyond ±32767 units (32 × the neutral distance) and angles
// beyond a full turn: such values are corrupt input, never motion.
inline constexpr int32_t kTranslationLimit = 32767;
inline constexpr int32_t kAngleLimit = 628319;

}  // namespace toon::fap
