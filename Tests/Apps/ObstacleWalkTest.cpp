// experiment h2's walking obstacle: it moves by its velocity and turns to face it at a limited
// rate; standing, it keeps its facing.
#include <gtest/gtest.h>

#include <numbers>

#include "Apps/Common/ObstacleWalk.h"
#include "Framework/Math/Pose2DMath.h"

namespace cuefusion::app {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ObstacleWalk, MovesByItsVelocityAndTurnsAtMostTheTurnLimit) {
  const Pose2D start{{1.0, 2.0}, 0.0};
  const Pose2D next = walkObstacle(start, {0.0, 0.1}, 0.5, 1.0);  // walks left, +pi/2 away
  EXPECT_DOUBLE_EQ(next.translation_m.x(), 1.0);
  EXPECT_DOUBLE_EQ(next.translation_m.y(), 2.05);
  EXPECT_DOUBLE_EQ(next.rotation_rad, 0.5);  // 1 rad/s for 0.5 s, not yet facing its way
}

TEST(ObstacleWalk, FacesTheWayItWalksOnceTurnedAndStaysSo) {
  Pose2D pose{{0.0, 0.0}, 0.0};
  const Eigen::Vector2d velocity(-0.1, -0.1);  // heading -3 pi / 4
  for (int i = 0; i < 100; ++i) pose = walkObstacle(pose, velocity, 1.0 / 30.0, 1.0);
  EXPECT_NEAR(pose.rotation_rad, -0.75 * kPi, 1e-12);
  EXPECT_NEAR(pose.translation_m.x(), -0.1 * 100.0 / 30.0, 1e-12);
}

TEST(ObstacleWalk, TurnsTheShortWayAcrossPi) {
  const Pose2D start{{0.0, 0.0}, 0.9 * kPi};
  const Pose2D next = walkObstacle(start, {-0.1, -0.01}, 0.1, 1.0);  // heading just below -pi
  // Short way: on through pi (0.1 rad further), not back round through 0.
  EXPECT_NEAR(normalizeAngle(next.rotation_rad - 0.9 * kPi), 0.1, 1e-12);
}

TEST(ObstacleWalk, StandingItKeepsItsFacing) {
  const Pose2D start{{0.5, -0.5}, 1.2};
  const Pose2D next = walkObstacle(start, Eigen::Vector2d::Zero(), 1.0, 1.0);
  EXPECT_DOUBLE_EQ(next.rotation_rad, 1.2);
  EXPECT_DOUBLE_EQ(next.translation_m.x(), 0.5);
  EXPECT_DOUBLE_EQ(next.translation_m.y(), -0.5);
}

}  // namespace
}  // namespace cuefusion::app
