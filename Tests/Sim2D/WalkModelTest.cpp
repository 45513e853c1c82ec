#include <gtest/gtest.h>

#include <cmath>

#include "Framework/Math/Pose2DMath.h"
#include "Sim2D/Robot/HeadModel.h"
#include "Sim2D/Robot/WalkModel.h"
#include "Sim2D/Simulator.h"
#include "SimTestScenes.h"

namespace cuefusion::sim2d {
namespace {

TEST(WalkModel, ClipsEachComponentToItsLimit) {
  const WalkLimits limits;
  const WalkModel walk(limits);
  const WalkRequest fast = walk.clip({1.0, -1.0, 5.0});
  EXPECT_DOUBLE_EQ(fast.vx_mps, limits.max_forward_mps);
  EXPECT_DOUBLE_EQ(fast.vy_mps, -limits.max_sideways_mps);
  EXPECT_DOUBLE_EQ(fast.omega_radps, limits.max_turn_radps);
  EXPECT_DOUBLE_EQ(walk.clip({-1.0, 0.0, 0.0}).vx_mps, -limits.max_backward_mps);
  const WalkRequest broken = walk.clip({NAN, INFINITY, NAN});
  EXPECT_EQ(broken.vx_mps, 0.0);
  EXPECT_EQ(broken.vy_mps, 0.0);
  EXPECT_EQ(broken.omega_radps, 0.0);
}

TEST(WalkModel, AcceleratesNoFasterThanTheLimit) {
  const WalkLimits limits;
  WalkModel walk(limits);
  const double dt = 1.0 / 60.0;
  double previous = 0.0;
  for (int i = 0; i < 60; ++i) {
    const double v = walk.step({1.0, 0.0, 0.0}, dt).vx_mps;
    EXPECT_LE(v - previous, limits.max_forward_accel_mps2 * dt + 1e-12);
    previous = v;
  }
  EXPECT_DOUBLE_EQ(previous, limits.max_forward_mps);  // 0.5 s of 0.5 m/s^2 reaches 0.25 m/s
  walk.step({0.0, 0.0, 0.0}, dt);
  EXPECT_NEAR(walk.velocity().vx_mps, limits.max_forward_mps - limits.max_forward_accel_mps2 * dt,
              1e-12);
}

TEST(WalkModel, SimulatedRobotRespectsSpeedAndAcceleration) {
  ScenarioSettings s = test::quietScene(6.0);
  s.robots = {test::goTo(0, -3.0, 0.0, 0.0, 4.0, 0.0, 1.0)};  // asks for 1 m/s
  Simulator sim(s, test::noCognition());
  double previous_speed = 0.0;
  Eigen::Vector2d previous = sim.robotPose(0).translation_m;
  while (!sim.finished()) {
    sim.runCycle();
    const Eigen::Vector2d now = sim.robotPose(0).translation_m;
    const double speed = (now - previous).norm() / Simulator::kCycle_s;
    EXPECT_LE(speed, s.walk.max_forward_mps + 1e-3);
    EXPECT_LE(speed - previous_speed, s.walk.max_forward_accel_mps2 * Simulator::kCycle_s + 1e-3);
    previous_speed = speed;
    previous = now;
  }
  EXPECT_NEAR(previous_speed, s.walk.max_forward_mps, 1e-3);
}

TEST(HeadModel, MovesWithinLimitsAtLimitedSpeed) {
  const HeadLimits limits;
  HeadModel head(limits);
  head.set(0.0, 0.0);
  HeadRequest request;
  request.yaw_rad = 3.0;  // beyond the limit
  request.pitch_rad = -2.0;
  request.speed_radps = 1.0;
  head.step(request, 0.1);
  EXPECT_NEAR(head.yaw_rad(), 0.1, 1e-12);
  EXPECT_NEAR(head.pitch_rad(), -0.1, 1e-12);
  for (int i = 0; i < 100; ++i) head.step(request, 0.1);
  EXPECT_DOUBLE_EQ(head.yaw_rad(), limits.max_yaw_rad);
  EXPECT_DOUBLE_EQ(head.pitch_rad(), limits.min_pitch_rad);
}

TEST(Odometry, ZeroNoiseIsExactlyTheTrueDisplacement) {
  ScenarioSettings s = test::quietScene(10.0);
  s.robots = {test::robotAt(0, 0.0, 0.0, 0.3, "random_walk")};
  Simulator sim(s, test::noCognition());
  const Pose2D start = sim.robotPose(0);
  sim.run();
  const Pose2D truth = relative(start, sim.robotPose(0));
  const Pose2D odometry = sim.odometry(0);
  EXPECT_GT(truth.translation_m.norm(), 0.3);
  EXPECT_NEAR(odometry.translation_m.x(), truth.translation_m.x(), 1e-6);
  EXPECT_NEAR(odometry.translation_m.y(), truth.translation_m.y(), 1e-6);
  EXPECT_NEAR(normalizeAngle(odometry.rotation_rad - truth.rotation_rad), 0.0, 1e-6);
}

TEST(Odometry, ScaleErrorDriftsByThatFraction) {
  ScenarioSettings s = test::quietScene(8.0);
  s.odometry.translation_scale_error = 0.05;
  s.robots = {test::goTo(0, -3.0, 0.0, 0.0, 4.0, 0.0)};
  Simulator sim(s, test::noCognition());
  sim.run();
  const double walked = sim.robotPose(0).translation_m.x() + 3.0;
  EXPECT_NEAR(sim.odometry(0).translation_m.x(), 1.05 * walked, 1e-4);
}

TEST(Walk, ScriptedTeleportPlacesTheRobotWithoutOdometryOrPath) {
  ScenarioSettings s = test::quietScene(1.0);
  RobotSettings r = test::robotAt(0, 0.0, 0.0, 0.0, "scripted");
  r.controller.script = {{0.5, 2.0, 1.0, 1.0, true}};
  s.robots = {r};
  Simulator sim(s, test::noCognition());
  sim.run();
  EXPECT_NEAR(sim.robotPose(0).translation_m.x(), 2.0, 1e-3);
  EXPECT_NEAR(sim.robotPose(0).translation_m.y(), 1.0, 1e-3);
  EXPECT_NEAR(sim.robotPose(0).rotation_rad, 1.0, 1e-3);
  EXPECT_NEAR(sim.odometry(0).translation_m.norm(), 0.0, 1e-6);
  EXPECT_NEAR(sim.records()[0].path_length_m, 0.0, 1e-6);
}

TEST(Walk, WaypointLoopVisitsEveryWaypoint) {
  ScenarioSettings s = test::quietScene(40.0);
  RobotSettings r = test::robotAt(0, 0.0, 0.0, 0.0, "waypoints");
  r.controller.waypoints = {{1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  s.robots = {r};
  Simulator sim(s, test::noCognition());
  sim.run();
  for (const auto& w : r.controller.waypoints) {
    double nearest = 1e9;
    for (const auto& sample : sim.records()[0].trajectory)
      nearest = std::min(nearest, (sample.pose.translation_m - Eigen::Vector2d(w[0], w[1])).norm());
    EXPECT_LT(nearest, r.controller.arrival_tolerance_m + 0.02);
  }
}

}  // namespace
}  // namespace cuefusion::sim2d
