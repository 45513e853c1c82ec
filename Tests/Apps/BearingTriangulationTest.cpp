#include "Apps/Common/BearingTriangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace cuefusion::app {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

BearingRay rayTowards(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return {from, std::atan2(d.y(), d.x())};
}

TEST(BearingTriangulationTest, RecoversAStillPointFromNoiseFreeBearings) {
  const Eigen::Vector2d obstacle(1.0, 2.5);
  std::vector<BearingRay> rays;
  rays.reserve(10);
  for (int k = 0; k < 10; ++k) rays.push_back(rayTowards({-3.0 + 0.08 * k, -2.0}, obstacle));
  const auto point = intersectBearings(rays);
  ASSERT_TRUE(point.has_value());
  EXPECT_NEAR(point->x(), obstacle.x(), 1e-9);
  EXPECT_NEAR(point->y(), obstacle.y(), 1e-9);
}

TEST(BearingTriangulationTest, TwoCrossingRaysMeetWhereTheyCross) {
  // From (0, 0) at 45 degrees and from (2, 0) at 135 degrees: they cross at (1, 1).
  const auto point = intersectBearings({{{0.0, 0.0}, kPi / 4}, {{2.0, 0.0}, 3 * kPi / 4}});
  ASSERT_TRUE(point.has_value());
  EXPECT_NEAR(point->x(), 1.0, 1e-12);
  EXPECT_NEAR(point->y(), 1.0, 1e-12);
}

TEST(BearingTriangulationTest, ParallelOrTooFewRaysGiveNothing) {
  EXPECT_FALSE(intersectBearings({}).has_value());
  EXPECT_FALSE(intersectBearings({{{0.0, 0.0}, 0.3}}).has_value());
  // Walking straight at the obstacle: every bearing the same, no parallax.
  EXPECT_FALSE(intersectBearings({{{0.0, 0.0}, 0.0}, {{0.5, 0.0}, 0.0}}).has_value());
  // 0.005 rad apart: 1 - cos = 1.25e-5, below the default spread.
  EXPECT_FALSE(intersectBearings({{{0.0, 0.0}, 0.0}, {{0.5, 0.0}, 0.005}}).has_value());
  EXPECT_TRUE(intersectBearings({{{0.0, 0.0}, 0.0}, {{0.5, 0.0}, 0.05}}).has_value());
}

TEST(BearingTriangulationTest, NonFiniteRaysAreIgnored) {
  const auto point = intersectBearings(
      {{{0.0, 0.0}, kPi / 4}, {{kNan, 0.0}, 0.0}, {{2.0, 0.0}, 3 * kPi / 4}, {{0.0, 0.0}, kInf}});
  ASSERT_TRUE(point.has_value());
  EXPECT_NEAR(point->x(), 1.0, 1e-12);
}

}  // namespace
}  // namespace cuefusion::app
