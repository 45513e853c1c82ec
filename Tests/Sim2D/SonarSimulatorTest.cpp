#include <gtest/gtest.h>

#include <cmath>

#include "Sim2D/Simulator.h"
#include "SimTestScenes.h"

namespace cuefusion::sim2d {
namespace {

using test::quietScene;
using test::robotAt;

/// Robot 0 at the centre facing +x and one other robot at distance_m, bearing_rad from it.
Simulator sceneWithObstacle(double distance_m, double bearing_rad,
                            ScenarioSettings s = quietScene()) {
  s.robots = {robotAt(0, 0.0, 0.0, 0.0), robotAt(1, distance_m * std::cos(bearing_rad),
                                                 distance_m * std::sin(bearing_rad), 0.0)};
  return Simulator(s, test::noCognition());
}

/// Nothing echoed: the reading is the no-echo value beyond the range, not a dropout's NaN.
bool noEcho(double reading_m) {
  const SonarSettings defaults;
  return reading_m == defaults.no_echo_reading_m && reading_m > defaults.max_range_m;
}

/// Range from the sensor (mount_forward_m ahead of the centre) to the obstacle's surface.
double surfaceRange(double distance_m, double bearing_rad) {
  const Eigen::Vector2d c(distance_m * std::cos(bearing_rad), distance_m * std::sin(bearing_rad));
  return (c - Eigen::Vector2d(0.05, 0.0)).norm() - PhysicsWorld::kRobotRadius_m;
}

TEST(SonarSimulator, ObstacleInLeftConeIsSeenOnlyByLeftSensorAtItsRange) {
  const double bearing = 50.0 * M_PI / 180.0;  // left cone covers -5..55 deg, right -55..5
  Simulator sim = sceneWithObstacle(1.0, bearing);
  const SonarData data = sim.measureSonar(0);
  ASSERT_TRUE(std::isfinite(data.left_distance_m));
  EXPECT_NEAR(data.left_distance_m, surfaceRange(1.0, bearing), 0.02);
  EXPECT_TRUE(noEcho(data.right_distance_m));
  EXPECT_TRUE(data.updated);
}

TEST(SonarSimulator, ObstacleInRightConeIsSeenOnlyByRightSensor) {
  const double bearing = -40.0 * M_PI / 180.0;
  Simulator sim = sceneWithObstacle(0.8, bearing);
  const SonarData data = sim.measureSonar(0);
  EXPECT_TRUE(noEcho(data.left_distance_m));
  ASSERT_TRUE(std::isfinite(data.right_distance_m));
  EXPECT_NEAR(data.right_distance_m, surfaceRange(0.8, bearing), 0.02);
}

TEST(SonarSimulator, ObstacleStraightAheadIsSeenByBoth) {
  Simulator sim = sceneWithObstacle(1.0, 0.0);
  const SonarData data = sim.measureSonar(0);
  EXPECT_NEAR(data.left_distance_m, surfaceRange(1.0, 0.0), 0.02);
  EXPECT_NEAR(data.right_distance_m, surfaceRange(1.0, 0.0), 0.02);
}

TEST(SonarSimulator, NoEchoBeyondMaxRangeOrBehind) {
  Simulator far = sceneWithObstacle(2.0, 0.0);
  EXPECT_TRUE(noEcho(far.measureSonar(0).left_distance_m));
  EXPECT_TRUE(noEcho(far.measureSonar(0).right_distance_m));
  Simulator behind = sceneWithObstacle(0.6, M_PI);
  EXPECT_TRUE(noEcho(behind.measureSonar(0).left_distance_m));
  EXPECT_TRUE(noEcho(behind.measureSonar(0).right_distance_m));
}

TEST(SonarSimulator, SeesWallsAndBoxesButNotTheBall) {
  ScenarioSettings s = quietScene();
  s.ball.enabled = true;
  s.ball.position_m = {0.6, 0.0};
  ObstacleSettings box;
  box.id = 100;
  box.pose = {0.9, -0.75, 0.0};  // in the right cone only; nearest corner (0.7, -0.55)
  box.size_m = {0.4, 0.4};
  s.obstacles = {box};
  // Facing the +y wall (carpet half width 3.7 m) from 1 m away.
  s.robots = {robotAt(0, 0.0, 0.0, 0.0), robotAt(1, -3.0, 2.7, M_PI / 2)};
  Simulator sim(s, test::noCognition());
  const SonarData robot0 = sim.measureSonar(0);
  EXPECT_TRUE(noEcho(robot0.left_distance_m)) << "the ball is below the sonar";
  EXPECT_NEAR(robot0.right_distance_m, std::hypot(0.7 - 0.05, 0.55), 0.03);
  const SonarData robot1 = sim.measureSonar(1);
  EXPECT_NEAR(robot1.left_distance_m, 3.7 - 2.7 - 0.05, 0.03);
}

TEST(SonarSimulator, DropoutsAndFalseEchoesFollowTheirProbabilities) {
  ScenarioSettings dropping = quietScene();
  dropping.sonar.dropout_probability = 1.0;
  Simulator a = sceneWithObstacle(1.0, 0.0, dropping);
  for (int i = 0; i < 20; ++i) {
    const SonarData d = a.measureSonar(0);
    EXPECT_TRUE(std::isnan(d.left_distance_m) && std::isnan(d.right_distance_m));
  }
  ScenarioSettings echoing = quietScene();
  echoing.sonar.false_echo_probability = 1.0;
  Simulator b = sceneWithObstacle(3.0, M_PI, echoing);  // nothing real in range
  for (int i = 0; i < 20; ++i) {
    const SonarData d = b.measureSonar(0);
    EXPECT_GE(d.left_distance_m, echoing.sonar.min_range_m);
    EXPECT_LE(d.left_distance_m, echoing.sonar.false_echo_max_m);
  }
}

TEST(SonarSimulator, NoiseHasTheConfiguredSpread) {
  ScenarioSettings noisy = quietScene();
  noisy.sonar.noise_sigma_m = 0.05;
  Simulator sim = sceneWithObstacle(1.0, 0.0, noisy);
  const double truth = sim.measureSonar(0).left_distance_m;  // first reading, noisy itself
  double sum = 0.0;
  double sum2 = 0.0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double r = sim.measureSonar(0).left_distance_m;
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, surfaceRange(1.0, 0.0), 0.02);
  EXPECT_NEAR(sigma, 0.05, 0.01);
  EXPECT_TRUE(std::isfinite(truth));
}

}  // namespace
}  // namespace cuefusion::sim2d
