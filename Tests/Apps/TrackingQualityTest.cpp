// TrackingQuality: the navigation experiment's score of TrackedObstacles against the truth.
#include "Apps/Common/TrackingQuality.h"

#include <gtest/gtest.h>

namespace cuefusion::app {
namespace {

GroundTruthObstacle robotAt(double x, double y, double vx = 0.0, double vy = 0.0) {
  GroundTruthObstacle o;
  o.position_m = {x, y};
  o.velocity_mps = {vx, vy};
  o.distance_m = o.position_m.norm();
  return o;
}

TrackedObstacle trackAt(double x, double y, double vx = 0.0, double vy = 0.0) {
  TrackedObstacle t;
  t.position_m = {x, y};
  t.velocity_mps = {vx, vy};
  t.position_covariance = Eigen::Matrix2d::Identity() * 0.01;  // 0.1 m per axis
  t.confirmed = true;
  return t;
}

TEST(TrackingQuality, ScoresMatchedMissedAndPhantomTracks) {
  GroundTruth truth;
  truth.valid = true;
  truth.obstacles = {robotAt(0.8, 0.0, 0.1, 0.0), robotAt(0.0, 1.0), robotAt(3.0, 0.0)};
  TrackedObstacles tracks;
  tracks.obstacles = {trackAt(0.9, 0.0, 0.1, 0.1),  // the first, 0.1 m and 0.1 m/s off
                      trackAt(-0.9, 0.0)};          // nothing there: a phantom
  TrackingQuality quality;
  quality.add(tracks, truth);
  const auto s = quality.summary();
  EXPECT_EQ(s["near_obstacle_cycles"], 2);  // the third is far
  EXPECT_DOUBLE_EQ(s["missed_fraction"].get<double>(), 0.5);
  EXPECT_NEAR(s["position_error_m"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(s["velocity_error_mps"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(s["position_nees"].get<double>(), 1.0, 1e-9);  // 0.1^2 / 0.01
  EXPECT_DOUBLE_EQ(s["phantoms_per_cycle"].get<double>(), 1.0);
}

TEST(TrackingQuality, TentativeTracksAndStaticObstaclesDoNotCount) {
  GroundTruth truth;
  truth.valid = true;
  GroundTruthObstacle box = robotAt(0.0, -0.7);
  box.is_robot = false;
  truth.obstacles = {robotAt(0.8, 0.0), box};
  TrackedObstacles tracks;
  tracks.obstacles = {trackAt(0.8, 0.0)};
  tracks.obstacles[0].confirmed = false;
  TrackingQuality quality;
  quality.add(tracks, truth);
  TrackingQuality other;
  other.add(tracks, truth);
  quality.merge(other);
  const auto s = quality.summary();
  EXPECT_EQ(s["near_obstacle_cycles"], 2);
  EXPECT_DOUBLE_EQ(s["missed_fraction"].get<double>(), 1.0);
  EXPECT_TRUE(s["position_error_m"].is_null());
  EXPECT_DOUBLE_EQ(s["phantoms_per_cycle"].get<double>(), 0.0);
}

}  // namespace
}  // namespace cuefusion::app
