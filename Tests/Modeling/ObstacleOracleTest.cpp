// ObstacleOracle: truth within range passes through exactly at zero noise; with memory_s it
// reports only what the camera saw, predicted from the sighting; invalid truth reports nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "Modules/Modeling/ObstacleOracle/ObstacleOracle.h"

namespace cuefusion {
namespace {

struct ObstacleOracleHarness {
  ObstacleOracle oracle;
  FrameInfo frame;
  GroundTruth truth;
  JointAngles joints;
  TrackedObstacles out;
  explicit ObstacleOracleHarness(ObstacleOracleParameters params = {}) {
    oracle.frame.bind(frame);
    oracle.truth.bind(truth);
    oracle.joints.bind(joints);
    oracle.setParameters(params);
    oracle.start(ModuleContext{});
    truth.valid = true;
  }
  /// An obstacle at a robot-frame position moving at a robot-frame velocity (robot at the
  /// field origin facing +x, so both frames agree).
  void place(int id, const Eigen::Vector2d& position, const Eigen::Vector2d& velocity) {
    GroundTruthObstacle o;
    o.id = id;
    o.position_m = position;
    o.velocity_mps = velocity;
    o.distance_m = position.norm();
    o.bearing_rad = std::atan2(position.y(), position.x());
    truth.obstacles.push_back(o);
  }
  const TrackedObstacles& run(double time_s) {
    frame.time_s = time_s;
    oracle.update(out);
    return out;
  }
};

TEST(ObstacleOracle, ZeroNoiseReportsTheTruthWithinRange) {
  ObstacleOracleHarness h;
  h.place(3, {1.0, 0.5}, {0.1, -0.2});
  h.place(4, {-3.0, 3.0}, {0.0, 0.0});  // 4.24 m: beyond range_m 4
  const TrackedObstacles& t = h.run(2.0);
  ASSERT_EQ(t.obstacles.size(), 1U);
  const TrackedObstacle& o = t.obstacles.front();
  EXPECT_EQ(o.id, 3);
  EXPECT_EQ(o.position_m, Eigen::Vector2d(1.0, 0.5));
  EXPECT_EQ(o.velocity_mps, Eigen::Vector2d(0.1, -0.2));
  EXPECT_TRUE(o.confirmed);
  EXPECT_DOUBLE_EQ(o.last_seen_s, 2.0);
  EXPECT_DOUBLE_EQ(o.distance_std_m, 0.01);  // min_reported_position_std_m
  EXPECT_NEAR(o.distance_m, std::sqrt(1.25), 1e-12);
}

TEST(ObstacleOracle, NoiseHasTheConfiguredSpreadAndIsReproducible) {
  ObstacleOracleParameters params;
  params.position_noise_m = 0.1;
  ObstacleOracleHarness a(params), b(params);
  a.place(1, {2.0, 0.0}, {0.0, 0.0});
  b.place(1, {2.0, 0.0}, {0.0, 0.0});
  double sum_sq = 0.0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d pa = a.run(i * 0.033).obstacles.front().position_m;
    EXPECT_EQ(pa, b.run(i * 0.033).obstacles.front().position_m);
    sum_sq += (pa - Eigen::Vector2d(2.0, 0.0)).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sum_sq / (2 * n)), 0.1, 0.005);
  EXPECT_DOUBLE_EQ(a.out.obstacles.front().distance_std_m, 0.1);
}

TEST(ObstacleOracle, MemoryReportsOnlyWhatTheCameraSawPredictedFromTheSighting) {
  ObstacleOracleParameters params;
  params.memory_s = 1.0;
  ObstacleOracleHarness h(params);
  h.place(1, {1.0, 0.0}, {0.0, 0.3});  // ahead, in view of a head looking ahead
  h.place(2, {0.0, 1.0}, {0.0, 0.0});  // beside: never in view
  ASSERT_EQ(h.run(0.0).obstacles.size(), 1U);
  EXPECT_EQ(h.out.obstacles.front().id, 1);
  // The head turns away: obstacle 1 is predicted at its sighting's velocity, wherever it
  // truly is, until memory_s has passed.
  h.joints.head_yaw_rad = -1.5;
  h.truth.obstacles.front().position_m = {5.0, 5.0};
  const TrackedObstacles& t = h.run(0.5);
  ASSERT_EQ(t.obstacles.size(), 1U);
  EXPECT_NEAR(t.obstacles.front().position_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(t.obstacles.front().position_m.y(), 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(t.obstacles.front().last_seen_s, 0.0);
  EXPECT_TRUE(h.run(1.2).obstacles.empty());
}

TEST(ObstacleOracle, MemoryDoesNotSeeRobotsNearerThanTheCameraMinimumRange) {
  ObstacleOracleParameters params;
  params.memory_s = 1.0;
  params.camera_min_range_m = 0.45;
  ObstacleOracleHarness h(params);
  h.place(1, {0.4, 0.0}, {0.0, 0.0});  // in the field of view, too near for the camera
  h.place(2, {0.5, 0.0}, {0.0, 0.0});
  const TrackedObstacles& t = h.run(0.0);
  ASSERT_EQ(t.obstacles.size(), 1U);
  EXPECT_EQ(t.obstacles.front().id, 2);
}

TEST(ObstacleOracle, DirectionsAreAllKnownWithoutMemoryAndTheCamerasViewWithIt) {
  ObstacleOracleHarness perfect;
  const auto& all = perfect.run(1.0).direction_unseen_s;
  ASSERT_EQ(all.size(), 36U);
  for (double age : all) EXPECT_EQ(age, 0.0);

  ObstacleOracleParameters params;
  params.memory_s = 3.0;
  ObstacleOracleHarness camera(params);
  camera.joints.head_yaw_rad = 0.0;
  camera.run(1.0);
  const auto& ages = camera.run(1.5).direction_unseen_s;
  ASSERT_EQ(ages.size(), 36U);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(0.0, 36))], 0.0);
  EXPECT_EQ(ages[static_cast<std::size_t>(directionSector(3.0, 36))],
            params.direction_unseen_cap_s);
}

TEST(ObstacleOracle, InvalidTruthReportsNothingAndIsCounted) {
  ObstacleOracleHarness h;
  h.place(1, {1.0, 0.0}, {0.0, 0.0});
  h.truth.valid = false;
  EXPECT_TRUE(h.run(0.0).obstacles.empty());
  EXPECT_EQ(h.oracle.invalidTruthCycles(), 1);
  h.truth.valid = true;
  h.truth.obstacles.front().position_m.x() = std::nan("");
  EXPECT_TRUE(h.run(0.1).obstacles.empty());
  EXPECT_EQ(h.out.dropped_measurements, 1);
  EXPECT_EQ(h.out.dropped_total, 1);
}

}  // namespace
}  // namespace cuefusion
