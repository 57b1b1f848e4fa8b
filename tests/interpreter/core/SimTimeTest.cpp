// SPDX-License-Identifier: GPL-3.0-or-later
// SimTime: the tick's length, how seconds round to ticks, how times print.
#include <gtest/gtest.h>

#include <limits>

#include "interpreter/model/SimTime.h"

namespace btsynth::interp {
namespace {

TEST(SimTime, SecondsRoundToTheNearestTick) {
  EXPECT_EQ(SimTime::ofSeconds(1.0)->ticks(), 10u);
  EXPECT_EQ(SimTime::ofSeconds(0.04)->ticks(), 0u);
  EXPECT_EQ(SimTime::ofSeconds(0.05)->ticks(), 1u);   // half away from zero
  EXPECT_EQ(SimTime::ofSeconds(2.46)->ticks(), 25u);
  EXPECT_EQ(SimTime::ofSeconds(1e9)->ticks(), 10'000'000'000u);
}

TEST(SimTime, OutOfRangeSecondsAreRefused) {
  EXPECT_FALSE(SimTime::ofSeconds(-0.1));
  EXPECT_FALSE(SimTime::ofSeconds(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(SimTime::ofSeconds(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(SimTime::ofSeconds(1e9 + 1));
  EXPECT_TRUE(SimTime::ofSeconds(5, 10));
  EXPECT_FALSE(SimTime::ofSeconds(11, 10));
}

TEST(SimTime, PrintsWithTheDecimalsATickNeeds) {
  EXPECT_EQ(SimTime::ofTicks(0).text(), "0.0 s");
  EXPECT_EQ(SimTime::ofTicks(123).text(), "12.3 s");
  EXPECT_EQ(SimTime::ofTicks(123).number(), "12.3");
  EXPECT_DOUBLE_EQ(SimTime::ofTicks(123).seconds(), 12.3);
  EXPECT_DOUBLE_EQ(SimTime::kTickSeconds, 0.1);
}

TEST(SimTime, Orders) {
  EXPECT_LT(SimTime::ofTicks(1), SimTime::ofTicks(2));
  EXPECT_EQ(SimTime::ofTicks(7), *SimTime::ofSeconds(0.7));
}

}  // namespace
}  // namespace btsynth::interp
