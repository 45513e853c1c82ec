// Grouping honours the expected errors; Eq. 3 weights are inversely proportional to them.
#include <gtest/gtest.h>

#include <cmath>

#include "Modules/Modeling/Tracking/MeasurementGrouping.h"

namespace cuefusion {
namespace {

SchemeMeasurement vision(Scheme s, double d, double b, double ed, double eb) {
  SchemeMeasurement m;
  m.scheme = s;
  m.distance_m = d;
  m.bearing_rad = b;
  m.distance_error_m = ed;
  m.bearing_error_rad = eb;
  return m;
}

SchemeMeasurement sonar(double d, double axis, double ed) {
  SchemeMeasurement m;
  m.scheme = Scheme::us;
  m.distance_m = d;
  m.bearing_rad = axis;
  m.distance_error_m = ed;
  m.bearing_known = false;
  m.cone_half_width_rad = 0.5236;
  return m;
}

TEST(Grouping, GroupsOnlyWithinTheSumOfExpectedErrors) {
  const GroupingOptions gate{1.0};
  const auto vc = vision(Scheme::vc, 2.0, 0.10, 0.2, 0.1);
  // Distance differs by 0.9, allowed 0.2 + 0.8 = 1.0: compatible.
  EXPECT_TRUE(compatible(vc, vision(Scheme::vm, 2.9, 0.12, 0.8, 0.03), gate));
  // Same difference with a confident VM (0.2 + 0.5 = 0.7 < 0.9): not grouped.
  EXPECT_FALSE(compatible(vc, vision(Scheme::vm, 2.9, 0.12, 0.5, 0.03), gate));
  // Bearings 0.2 apart, allowed 0.1 + 0.03: not grouped.
  EXPECT_FALSE(compatible(vc, vision(Scheme::vm, 2.0, 0.30, 0.8, 0.03), gate));
  // A wider gate admits it.
  EXPECT_TRUE(compatible(vc, vision(Scheme::vm, 2.0, 0.30, 0.8, 0.03), GroupingOptions{2.0}));
}

TEST(Grouping, SameSchemeIsNeverGrouped) {
  EXPECT_FALSE(compatible(vision(Scheme::vm, 2.0, 0.0, 1.0, 0.1),
                          vision(Scheme::vm, 2.0, 0.0, 1.0, 0.1), GroupingOptions{}));
}

TEST(Grouping, SonarConeMustContainTheVisionBearing) {
  const auto us = sonar(1.0, 0.4363, 0.05);
  EXPECT_TRUE(compatible(us, vision(Scheme::vc, 1.1, 0.6, 0.1, 0.05), GroupingOptions{}));
  EXPECT_FALSE(compatible(us, vision(Scheme::vc, 1.1, -0.4, 0.1, 0.05), GroupingOptions{}));
}

TEST(Grouping, TwoObstaclesMakeTwoGroups) {
  const std::vector<SchemeMeasurement> ms{
      vision(Scheme::vc, 1.5, 0.3, 0.15, 0.1), vision(Scheme::vm, 1.7, -0.3, 0.8, 0.03),
      vision(Scheme::vc, 1.6, -0.29, 0.15, 0.1), vision(Scheme::vm, 2.0, 0.31, 0.8, 0.03),
      sonar(1.45, 0.4363, 0.05)};
  const auto groups = groupMeasurements(ms, GroupingOptions{1.0});
  ASSERT_EQ(groups.size(), 2U);
  EXPECT_EQ(groups[0], (std::vector<int>{0, 3, 4}));
  EXPECT_EQ(groups[1], (std::vector<int>{1, 2}));
}

TEST(Grouping, Equation3WeightsInverselyProportionalToExpectedError) {
  const std::vector<SchemeMeasurement> ms{vision(Scheme::vc, 2.0, 0.10, 0.2, 0.1),
                                          vision(Scheme::vm, 2.6, 0.04, 0.6, 0.02),
                                          sonar(1.9, 0.4363, 0.05)};
  const FusedMeasurement f = fuseGroup(ms, {0, 1, 2});
  // w_d ~ (1/0.2, 1/0.6, 1/0.05) = (5, 5/3, 20) / (80/3)
  const double wsum = 5.0 + 5.0 / 3.0 + 20.0;
  EXPECT_NEAR(f.distance_m, (5.0 * 2.0 + 5.0 / 3.0 * 2.6 + 20.0 * 1.9) / wsum, 1e-12);
  // bearing from vision only: w ~ (10, 50)
  EXPECT_NEAR(f.bearing_rad, (10.0 * 0.10 + 50.0 * 0.04) / 60.0, 1e-12);
  EXPECT_TRUE(f.bearing_known);
  EXPECT_EQ(f.schemes, scheme_us | scheme_vc | scheme_vm);
  // With w ~ 1/e every member contributes the same w^2 e^2: sqrt(3) / (80/3).
  EXPECT_NEAR(f.distance_error_m, std::sqrt(3.0) / wsum, 1e-12);
}

TEST(Grouping, InverseVarianceWeightsBeatTheBestMember) {
  const std::vector<SchemeMeasurement> ms{vision(Scheme::vc, 2.0, 0.10, 0.2, 0.1),
                                          vision(Scheme::vm, 2.6, 0.04, 0.6, 0.02),
                                          sonar(1.9, 0.4363, 0.05)};
  const FusedMeasurement f = fuseGroup(ms, {0, 1, 2}, 2.0);
  const double wsum = 25.0 + 1.0 / 0.36 + 400.0;
  EXPECT_NEAR(f.distance_m, (25.0 * 2.0 + 2.6 / 0.36 + 400.0 * 1.9) / wsum, 1e-12);
  EXPECT_LT(f.distance_error_m, 0.05);
}

TEST(Grouping, SonarOnlyGroupSitsOnTheConeAxisWithWideBearing) {
  const std::vector<SchemeMeasurement> ms{sonar(0.8, -0.4363, 0.05)};
  const FusedMeasurement f = fuseGroup(ms, {0});
  EXPECT_FALSE(f.bearing_known);
  EXPECT_DOUBLE_EQ(f.bearing_rad, -0.4363);
  EXPECT_NEAR(f.bearing_error_rad, 0.5236 / std::sqrt(3.0), 1e-12);
}

}  // namespace
}  // namespace cuefusion

namespace cuefusion {
namespace {

TEST(PolarCovariance, PolarStdRecoversTheAxesItWasBuiltFrom) {
  const double bearing = 0.7;
  const Eigen::Vector2d position = 2.0 * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  const PolarStd spread = polarStd(position, polarCovariance(bearing, 0.15, 0.06));
  EXPECT_NEAR(spread.distance_std_m, 0.15, 1e-12);
  EXPECT_NEAR(spread.bearing_std_rad, 0.06 / 2.0, 1e-12);
}

}  // namespace
}  // namespace cuefusion
