// SPDX-License-Identifier: GPL-3.0-or-later
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "toon/fap/expression.h"
#include "toon/fap/fap_table.h"
#include "toon/fap/feature_point.h"
#include "toon/fap/viseme.h"

using namespace toon::fap;

// Facts checked by hand against ../shared/reference/mpeg4-fba.md §3–§5.
TEST_CASE("fapTable: open_jaw is FAP 3, MNS, unidirectional, down, group 2, FP 2.1, step 4") {
  const FapInfo& f = fapInfo(Fap::open_jaw);
  CHECK(f.name == "open_jaw");
  CHECK(f.unit == Fapu::mns);
  CHECK(f.direction == Direction::unidirectional);
  CHECK(f.positive == "down");
  CHECK(f.group == 2);
  CHECK(f.point == FeaturePointId{2, 1});
  CHECK(f.quant_step == 4);
  CHECK(f.axis == std::array<float, 3>{0, -1, 0});
}

TEST_CASE("fapTable: close_t_l_eyelid is counted in IRISD (not MNS as in Xface)") {
  CHECK(fapInfo(Fap::close_t_l_eyelid).unit == Fapu::irisd);
  CHECK(fapInfo(Fap::close_t_l_eyelid).point == FeaturePointId{3, 1});
  CHECK(fapInfo(Fap::close_b_r_eyelid).positive == "up");
}

TEST_CASE("fapTable: eyeball and head FAPs are rotations in AU with their quantiser steps") {
  CHECK(fapInfo(Fap::yaw_l_eyeball).unit == Fapu::au);
  CHECK(fapInfo(Fap::yaw_l_eyeball).quant_step == 128);
  CHECK(fapInfo(Fap::yaw_l_eyeball).motion == Motion::rotation);
  CHECK(fapInfo(Fap::pitch_r_eyeball).point == FeaturePointId{3, 6});
  CHECK(fapInfo(Fap::head_pitch).quant_step == 170);
  CHECK(fapInfo(Fap::head_roll).point == FeaturePointId{7, 1});
  CHECK(fapInfo(Fap::head_yaw).positive == "left");
}

TEST_CASE("fapTable: tongue_roll moves 6.3 and 6.4, unidirectional, step 512") {
  const FapInfo& f = fapInfo(Fap::tongue_roll);
  CHECK(f.point == FeaturePointId{6, 3});
  CHECK(f.point2 == FeaturePointId{6, 4});
  CHECK(f.direction == Direction::unidirectional);
  CHECK(f.quant_step == 512);
}

TEST_CASE("fapTable: depress_chin is FAP 18 and pull_r_ear is FAP 68") {
  CHECK(fapInfo(Fap::depress_chin).name == "depress_chin");
  CHECK(static_cast<int>(Fap::depress_chin) == 18);
  CHECK(fapInfo(Fap::pull_r_ear).point == FeaturePointId{10, 4});
  CHECK(fapInfo(Fap::pull_r_ear).unit == Fapu::ens);
  CHECK(fapInfo(Fap::stretch_l_cornerlip).unit == Fapu::mw);
  CHECK(fapInfo(Fap::thrust_r_eyeball).unit == Fapu::es);
}

TEST_CASE("fapTable: the ten groups hold 2/16/12/8/4/5/3/10/4/4 FAPs") {
  const int expected[] = {2, 16, 12, 8, 4, 5, 3, 10, 4, 4};
  int count[11] = {};
  for (const FapInfo& f : fapTable())
    ++count[f.group];
  for (int g = 1; g <= 10; ++g)
    CHECK(count[g] == expected[g - 1]);
}

TEST_CASE("fapTable: names are unique and look up both ways") {
  std::set<std::string_view> names;
  for (const FapInfo& f : fapTable()) {
    names.insert(f.name);
    CHECK(fapByName(f.name) == f.fap);
    CHECK(fapByNumber(static_cast<int>(f.fap)) == f.fap);
  }
  CHECK(names.size() == kFapCount);
  CHECK(fapByName("open_jaw") == Fap::open_jaw);
  CHECK_FALSE(fapByName("open_mouth"));
  CHECK_FALSE(fapByNumber(0));
  CHECK_FALSE(fapByNumber(69));
}

TEST_CASE("fapTable: translation axes are unit vectors that match the positive direction") {
  for (const FapInfo& f : fapTable()) {
    if (f.motion != Motion::translation) continue;
    const float len2 = f.axis[0] * f.axis[0] + f.axis[1] * f.axis[1] + f.axis[2] * f.axis[2];
    CHECK(len2 == doctest::Approx(1.0f));
    if (f.positive == "down") CHECK(f.axis[1] == -1.0f);
    if (f.positive == "up") CHECK(f.axis[1] == 1.0f);
    if (f.positive == "left") CHECK(f.axis[0] == 1.0f);
    if (f.positive == "right") CHECK(f.axis[0] == -1.0f);
    if (f.positive == "forward") CHECK(f.axis[2] == 1.0f);
  }
}

TEST_CASE("featurePointTable: 84 points in groups of 14/14/6/4/4/1/10/15/10/6, 46 moved by FAPs") {
  int count[12] = {};
  int driven = 0;
  for (const FeaturePointInfo& p : featurePointTable()) {
    ++count[p.id.group];
    driven += isFapDriven(p.id);
  }
  const int expected[] = {14, 14, 6, 4, 4, 1, 10, 15, 10, 6};
  for (int g = 2; g <= 11; ++g)
    CHECK(count[g] == expected[g - 2]);
  CHECK(driven == 46);
  CHECK(isFapDriven({7, 1}));
  CHECK_FALSE(isFapDriven({9, 15}));
}

TEST_CASE("featurePointTable: 3.5 is the left pupil and 9.15 the bottom middle of the nose") {
  CHECK(featurePointTable()[static_cast<size_t>(*featurePointIndex({3, 5}))].description ==
        "Center of the pupil of left eye");
  CHECK(featurePointTable()[static_cast<size_t>(*featurePointIndex({9, 15}))].description ==
        "Bottom middle edge of nose");
  CHECK(featurePointIndex({2, 1}) == 0);
  CHECK(featurePointIndex({11, 6}) == 83);
}

TEST_CASE("featurePointByName: parses the 84 ids and rejects the rest") {
  for (int i = 0; i < kFeaturePointCount; ++i) {
    const FeaturePointId id = featurePointAt(i);
    CHECK(featurePointByName(featurePointName(id)) == id);
  }
  CHECK_FALSE(featurePointByName("1.1"));
  CHECK_FALSE(featurePointByName("2.15"));
  CHECK_FALSE(featurePointByName("3."));
  CHECK_FALSE(featurePointByName(".5"));
  CHECK_FALSE(featurePointByName("3.5x"));
  CHECK_FALSE(featurePointByName("35"));
  CHECK_FALSE(featurePointByName(""));
}

TEST_CASE("visemeTable: 15 visemes, aa is 10 for A:, PP is 1 for p b m") {
  CHECK(visemeTable().size() == 15);
  CHECK(visemeInfo(Viseme::aa).phonemes == "A:");
  CHECK(static_cast<int>(Viseme::aa) == 10);
  CHECK(visemeByName("PP") == Viseme::PP);
  CHECK(visemeByName("pp") == Viseme::PP);
  CHECK(visemeInfo(Viseme::PP).phonemes == "p, b, m");
  CHECK(visemeByNumber(14) == Viseme::ou);
  CHECK_FALSE(visemeByNumber(15));
  CHECK_FALSE(visemeByName("xx"));
}

TEST_CASE("expressionTable: the six expressions, joy 1 to surprise 6") {
  CHECK(expressionByName("joy") == Expression::joy);
  CHECK(expressionByName("SURPRISE") == Expression::surprise);
  CHECK(static_cast<int>(Expression::surprise) == 6);
  CHECK(expressionInfo(Expression::disgust).name == "disgust");
  CHECK(expressionByNumber(0) == Expression::neutral);
  CHECK_FALSE(expressionByNumber(7));
}

TEST_CASE("packViseme: every field combination packs and unpacks, 0 is silence, 10 is aa") {
  for (uint8_t s1 = 0; s1 < kVisemeCount; ++s1) {
    for (uint8_t s2 = 0; s2 < kVisemeCount; ++s2) {
      for (uint8_t b = 0; b <= kBlendMax; ++b) {
        for (bool def : {false, true}) {
          const VisemeFap v{s1, s2, b, def};
          REQUIRE(unpackViseme(packViseme(v)) == v);
        }
      }
    }
  }
  CHECK(packViseme(VisemeFap{}) == 0);
  CHECK(unpackViseme(10) == VisemeFap{10, 0, 63, false});
  CHECK(unpackViseme(320110) == VisemeFap{10, 1, 31, false});
  CHECK_FALSE(unpackViseme(15));
  CHECK_FALSE(unpackViseme(1500));
  CHECK_FALSE(unpackViseme(640000));
  CHECK_FALSE(unpackViseme(-1));
  CHECK_FALSE(unpackViseme(2000000));
}

TEST_CASE("packExpression: every field combination packs and unpacks, 631 is full joy") {
  for (uint8_t s1 = 0; s1 < kExpressionCount; ++s1) {
    for (uint8_t i1 = 0; i1 <= kIntensityMax; i1 += 7) {
      for (uint8_t s2 = 0; s2 < kExpressionCount; ++s2) {
        for (uint8_t i2 = 0; i2 <= kIntensityMax; i2 += 9) {
          for (int bits = 0; bits < 4; ++bits) {
            const ExpressionFap e{s1, i1, s2, i2, (bits & 1) != 0, (bits & 2) != 0};
            REQUIRE(unpackExpression(packExpression(e)) == e);
          }
        }
      }
    }
  }
  CHECK(unpackExpression(631) == ExpressionFap{1, 63, 0, 0, false, false});
  CHECK_FALSE(unpackExpression(7));
  CHECK_FALSE(unpackExpression(641));
  CHECK_FALSE(unpackExpression(2000000));
  CHECK_FALSE(unpackExpression(20000000));
}
