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
  quality.add(0.0, tracks, truth);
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
  quality.add(0.0, tracks, truth);
  TrackingQuality other;
  other.add(0.0, tracks, truth);
  quality.merge(other);
  const auto s = quality.summary();
  EXPECT_EQ(s["near_obstacle_cycles"], 2);
  EXPECT_DOUBLE_EQ(s["missed_fraction"].get<double>(), 1.0);
  EXPECT_TRUE(s["position_error_m"].is_null());
  EXPECT_DOUBLE_EQ(s["phantoms_per_cycle"].get<double>(), 0.0);
}

TEST(TrackingQuality, ScoresTheVelocityATrackHadWhenItWasLastSeenBeforeLeavingTheView) {
  GroundTruth truth;
  truth.valid = true;
  truth.obstacles = {robotAt(2.0, 0.0, 0.1, 0.0)};  // beyond near_m: still scored here
  TrackedObstacles tracks;
  tracks.obstacles = {trackAt(2.0, 0.1, 0.1, 0.2)};
  tracks.obstacles[0].id = 7;
  TrackingQuality quality;
  // Seen at 0.0 and 0.1 s (velocity 0.2 and then 0.1 m/s off), then unseen.
  tracks.obstacles[0].last_seen_s = 0.0;
  quality.add(0.0, tracks, truth);
  tracks.obstacles[0].velocity_mps = {0.1, 0.1};
  tracks.obstacles[0].last_seen_s = 0.1;
  quality.add(0.1, tracks, truth);
  // Unseen for 0.9 s: not yet gone. The velocity it now predicts with does not matter.
  tracks.obstacles[0].velocity_mps = {0.5, 0.5};
  quality.add(1.0, tracks, truth);
  EXPECT_EQ(quality.summary()["left_view"], 0);
  quality.add(1.1, tracks, truth);  // 1.0 s unseen: it left the view, 0.1 m/s off when last seen
  quality.add(1.2, tracks, truth);  // counted once
  const auto s = quality.summary();
  EXPECT_EQ(s["left_view"], 1);
  EXPECT_NEAR(s["velocity_error_left_view_mps"].get<double>(), 0.1, 1e-12);
}

TEST(TrackingQuality, TracksDroppedOrOfNoRobotNeverCountAsLeavingTheView) {
  GroundTruth truth;
  truth.valid = true;
  truth.obstacles = {robotAt(1.0, 0.0)};
  TrackedObstacles seen;
  seen.obstacles = {trackAt(1.0, 0.0), trackAt(-1.0, 0.0)};  // the second: a phantom
  seen.obstacles[0].id = 1;
  seen.obstacles[1].id = 2;
  TrackingQuality quality;
  quality.add(0.0, seen, truth);
  // Track 1 is dropped before it has been unseen for 1 s; the phantom goes unseen.
  TrackedObstacles later;
  later.obstacles = {seen.obstacles[1]};
  quality.add(0.5, later, truth);
  quality.add(2.0, later, truth);
  TrackedObstacles back = seen;  // track 1 reappears long after: not remembered any more
  back.obstacles[0].last_seen_s = 0.0;
  quality.add(3.0, back, truth);
  const auto s = quality.summary();
  EXPECT_EQ(s["left_view"], 0);
  EXPECT_TRUE(s["velocity_error_left_view_mps"].is_null());
}

}  // namespace
}  // namespace cuefusion::app
