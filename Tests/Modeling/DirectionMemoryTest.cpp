// DirectionMemory: which directions around the robot a sensor looked at, and how long ago.
#include "Modules/Modeling/Tracking/DirectionMemory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace cuefusion {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DirectionMemory, NeverLookedAtIsTheCapAndALookAheadIsFreshOnlyAhead) {
  DirectionMemory memory(36);
  for (double age : memory.unseen(0.0, 5.0, 30.0)) EXPECT_EQ(age, 30.0);
  memory.observe(0.0, -0.42, 0.42, 5.0);
  const auto ages = memory.unseen(0.0, 7.0, 30.0);
  ASSERT_EQ(ages.size(), 36U);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(0.0, 36))], 2.0);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(0.4, 36))], 2.0);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(-0.4, 36))], 2.0);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(0.6, 36))], 30.0);  // beyond the view
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(kPi, 36))], 30.0);  // behind
}

TEST(DirectionMemory, SectorsStayPutInTheOdometryFrameWhileTheRobotTurns) {
  DirectionMemory memory(36);
  memory.observe(0.0, -0.05, 0.05, 1.0);  // looked straight ahead at heading 0
  // The robot turned 90 degrees left: what it looked at is now on its right.
  const auto ages = memory.unseen(kPi / 2.0, 2.0, 30.0);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(-kPi / 2.0, 36))], 1.0);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(0.0, 36))], 30.0);
}

TEST(DirectionMemory, ASpanAcrossBehindWrapsAndANarrowSpanMarksItsSector) {
  DirectionMemory memory(8);  // 45 degree sectors
  memory.observe(0.0, kPi - 0.1, kPi + 0.1, 3.0);
  auto ages = memory.unseen(0.0, 3.0, 10.0);
  EXPECT_EQ(ages[0], 0.0);  // just left of -pi (behind, right side)
  EXPECT_EQ(ages[7], 0.0);  // just right of pi (behind, left side)
  for (int k = 1; k < 7; ++k) EXPECT_EQ(ages[static_cast<std::size_t>(k)], 10.0) << k;
  memory.observe(0.0, 0.3, 0.3, 4.0);  // a zero-width look
  ages = memory.unseen(0.0, 4.0, 10.0);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(0.3, 8))], 0.0);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(-0.3, 8))], 10.0);
}

TEST(DirectionMemory, AFullTurnMarksEverySectorAndOlderLooksDoNotOverwriteNewerOnes) {
  DirectionMemory memory(12);
  memory.observe(0.0, -kPi, kPi, 2.0);
  memory.observe(0.0, -0.1, 0.1, 1.0);  // out of order: older than what is stored
  for (double age : memory.unseen(0.3, 5.0, 30.0)) EXPECT_EQ(age, 3.0);
}

TEST(DirectionMemory, NonFiniteOrReversedLooksAreIgnored) {
  DirectionMemory memory(12);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  memory.observe(nan, -0.1, 0.1, 1.0);
  memory.observe(0.0, nan, 0.1, 1.0);
  memory.observe(0.0, 0.2, -0.2, 1.0);
  memory.observe(0.0, -0.1, 0.1, std::numeric_limits<double>::infinity());
  for (double age : memory.unseen(0.0, 2.0, 30.0)) EXPECT_EQ(age, 30.0);
  for (double age : memory.unseen(nan, 2.0, 30.0)) EXPECT_EQ(age, 30.0);
  EXPECT_EQ(DirectionMemory(0).sectors(), 1);
}

}  // namespace
}  // namespace cuefusion
