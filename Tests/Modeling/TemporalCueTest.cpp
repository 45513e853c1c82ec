// Eq. 4 on worked cases: a still obstacle is recovered exactly from noise-free bearings, a
// moving one with known motion too, and degenerate geometry is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "Framework/Math/Pose2DMath.h"
#include "Modules/Modeling/Tracking/TemporalCue.h"

namespace cuefusion {
namespace {

/// The bearing of a field-frame point seen from a robot pose.
double bearingTo(const Pose2D& robot, const Eigen::Vector2d& point) {
  const Eigen::Vector2d p = inverseTransformPoint(robot, point);
  return std::atan2(p.y(), p.x());
}

Pose2D pose(double x, double y, double rotation) {
  Pose2D p;
  p.translation_m = {x, y};
  p.rotation_rad = rotation;
  return p;
}

TEST(TemporalCue, PaperFigure3bWorkedCase) {
  // Robot walks along x from A = (0, 0) to B = (0.5, 0); obstacle still at (3, 1).
  // a = 2.5, b = 0.5: tan(theta_n-1) = 1 / 3, tan(theta_n) = 1 / 2.5, h2 = 1.
  const double h2 = equation4H2(std::atan(1.0 / 3.0), std::atan(1.0 / 2.5), 0.5, 0.0, 0.0);
  EXPECT_NEAR(h2, 1.0, 1e-12);
  // Obstacle moves from C = (3, 1) to D = (2.8, 1.3): x = 0.2 towards the robot, y = 0.3.
  const double moving = equation4H2(std::atan(1.0 / 3.0), std::atan(1.3 / 2.3), 0.5, 0.2, 0.3);
  EXPECT_NEAR(moving, 1.3, 1e-12);
}

TEST(TemporalCue, StillObstacleRecoveredExactly) {
  const Eigen::Vector2d obstacle(2.6, -0.9);
  const Pose2D a = pose(0.0, 0.0, 0.0);
  const Pose2D b = pose(0.4, 0.05, 0.0);
  const Triangulation t = triangulate({a, bearingTo(a, obstacle), 0.0},
                                      {b, bearingTo(b, obstacle), 1.0}, Eigen::Vector2d::Zero());
  ASSERT_TRUE(t.valid());
  const Eigen::Vector2d expected = inverseTransformPoint(b, obstacle);
  EXPECT_NEAR(t.distance_m, expected.norm(), 1e-9);
  EXPECT_NEAR(t.position_m.x(), expected.x(), 1e-9);
  EXPECT_NEAR(t.position_m.y(), expected.y(), 1e-9);
}

TEST(TemporalCue, MatchesEquation4AsPrintedInTheMotionFrame) {
  const Eigen::Vector2d obstacle(3.0, 1.2);
  const Pose2D a = pose(0.0, 0.0, 0.0);
  const Pose2D b = pose(0.6, 0.0, 0.0);
  const Triangulation t = triangulate({a, bearingTo(a, obstacle), 0.0},
                                      {b, bearingTo(b, obstacle), 1.0}, Eigen::Vector2d::Zero());
  ASSERT_TRUE(t.valid());
  EXPECT_NEAR(t.h2_m, equation4H2(bearingTo(a, obstacle), bearingTo(b, obstacle), 0.6, 0.0, 0.0),
              1e-12);
  EXPECT_NEAR(t.h2_m, 1.2, 1e-12);
}

TEST(TemporalCue, MovingObstacleWithKnownMotionRecoveredExactly) {
  // The robot walks diagonally and turns; the obstacle walks too.
  const Eigen::Vector2d before(3.0, 1.0);
  const Eigen::Vector2d after(2.7, 1.4);
  const Pose2D a = pose(0.2, -0.3, 0.3);
  const Pose2D b = pose(0.6, -0.1, 0.1);
  const Eigen::Vector2d motion_in_b = Eigen::Rotation2Dd(-b.rotation_rad) * (after - before);
  const Triangulation t =
      triangulate({a, bearingTo(a, before), 0.0}, {b, bearingTo(b, after), 1.0}, motion_in_b);
  ASSERT_TRUE(t.valid());
  const Eigen::Vector2d expected = inverseTransformPoint(b, after);
  EXPECT_NEAR(t.distance_m, expected.norm(), 1e-9);
  EXPECT_NEAR(t.position_m.x(), expected.x(), 1e-9);
  EXPECT_NEAR(t.position_m.y(), expected.y(), 1e-9);
  // Ignoring the motion gives a different (wrong) distance.
  const Triangulation still =
      triangulate({a, bearingTo(a, before), 0.0}, {b, bearingTo(b, after), 1.0}, {0.0, 0.0});
  EXPECT_GT(std::abs(still.distance_m - expected.norm()), 0.1);
}

TEST(TemporalCue, ObstacleAbeamIsFine) {
  // Bearings near 90 degrees make Eq. 4's tangents blow up; the sine form does not.
  const Eigen::Vector2d obstacle(0.5, 2.0);
  const Pose2D a = pose(0.0, 0.0, 0.0);
  const Pose2D b = pose(0.5, 0.0, 0.0);
  const Triangulation t = triangulate({a, bearingTo(a, obstacle), 0.0},
                                      {b, bearingTo(b, obstacle), 1.0}, Eigen::Vector2d::Zero());
  ASSERT_TRUE(t.valid());
  EXPECT_NEAR(t.distance_m, 2.0, 1e-9);
}

TEST(TemporalCue, DegenerateGeometryFallsBack) {
  const Eigen::Vector2d obstacle(3.0, 0.5);
  const Pose2D a = pose(0.0, 0.0, 0.0);
  const Pose2D near = pose(0.01, 0.0, 0.0);
  EXPECT_EQ(triangulate({a, bearingTo(a, obstacle), 0.0}, {near, bearingTo(near, obstacle), 1.0},
                        {0.0, 0.0})
                .status,
            TriangulationStatus::short_baseline);
  // Walking straight at the obstacle: the bearings stay equal.
  const Eigen::Vector2d ahead(3.0, 0.0);
  const Pose2D b = pose(0.5, 0.0, 0.0);
  EXPECT_EQ(
      triangulate({a, bearingTo(a, ahead), 0.0}, {b, bearingTo(b, ahead), 1.0}, {0.0, 0.0}).status,
      TriangulationStatus::small_parallax);
  // Bearings that diverge the wrong way put the obstacle behind.
  EXPECT_EQ(triangulate({a, 0.3, 0.0}, {b, 0.2, 1.0}, {0.0, 0.0}).status,
            TriangulationStatus::behind);
}

TEST(TemporalCue, DistanceStdGrowsAsParallaxShrinks) {
  const Pose2D a = pose(0.0, 0.0, 0.0);
  const Pose2D b = pose(0.5, 0.0, 0.0);
  const Eigen::Vector2d wide(1.5, 1.0);
  const Eigen::Vector2d narrow(4.0, 0.6);
  const double s_wide = triangulationDistanceStd(
      {a, bearingTo(a, wide), 0.0}, {b, bearingTo(b, wide), 1.0}, {0, 0}, 0.01, 0.0, 0.0);
  const double s_narrow = triangulationDistanceStd(
      {a, bearingTo(a, narrow), 0.0}, {b, bearingTo(b, narrow), 1.0}, {0, 0}, 0.01, 0.0, 0.0);
  EXPECT_GT(s_wide, 0.0);
  EXPECT_GT(s_narrow, 5.0 * s_wide);
}

}  // namespace
}  // namespace cuefusion
