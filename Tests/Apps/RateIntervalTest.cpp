#include "Apps/Common/RateInterval.h"

#include <gtest/gtest.h>

namespace cuefusion::app {
namespace {

TEST(RateIntervalTest, MatchesTheWilsonFormulaForFiveInAHundred) {
  // p = 0.05, n = 100, z = 1.96: centre 0.0666, half-width 0.0451 (hand-computed).
  const RateInterval r = wilsonInterval(5, 100);
  EXPECT_NEAR(r.low, 0.02154, 1e-4);
  EXPECT_NEAR(r.high, 0.11175, 1e-4);
}

TEST(RateIntervalTest, ZeroEventsStillLeaveAnUpperBound) {
  // No collision in 100 trials does not mean a rate of 0: up to 3.7 % is consistent with it.
  const RateInterval r = wilsonInterval(0, 100);
  EXPECT_NEAR(r.low, 0.0, 1e-12);
  EXPECT_NEAR(r.high, 0.03699, 1e-4);
  const RateInterval all = wilsonInterval(100, 100);
  EXPECT_NEAR(all.low, 1.0 - 0.03699, 1e-4);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
}

TEST(RateIntervalTest, NarrowsWithMoreTrials) {
  const RateInterval hundred = wilsonInterval(3, 100);
  const RateInterval thousand = wilsonInterval(30, 1000);
  EXPECT_LT(thousand.high - thousand.low, 0.5 * (hundred.high - hundred.low));
  EXPECT_LT(thousand.low, 0.03);
  EXPECT_GT(thousand.high, 0.03);
}

TEST(RateIntervalTest, BadCountsGiveTheWholeRange) {
  for (const RateInterval r :
       {wilsonInterval(1, 0), wilsonInterval(-1, 10), wilsonInterval(11, 10)}) {
    EXPECT_DOUBLE_EQ(r.low, 0.0);
    EXPECT_DOUBLE_EQ(r.high, 1.0);
  }
}

}  // namespace
}  // namespace cuefusion::app
