// ObstacleModel on constructed inputs: fusion with a scheme missing, stale-track removal, bad
// measurements counted, grouping of agreeing schemes, temporal correction of distances.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "Framework/Math/Pose2DMath.h"
#include "Modules/Modeling/ObstacleModel/ObstacleModel.h"

namespace cuefusion {
namespace {

/// Binds an ObstacleModel to inputs the test sets per cycle.
class Harness {
 public:
  Harness() {
    model.setErrorModels(SchemeErrorModels::paperDefaults());
    model.frame.bind(frame);
    model.odometry.bind(odometry);
    model.joints.bind(joints);
    model.sonar.bind(sonar);
    model.color.bind(color);
    model.features.bind(features);
  }
  void cycle() {
    model.update(out);
    ++frame.cycle;
    frame.time_s += frame.cycle_time_s;
    sonar = {};
    color = {};
    features = {};
  }
  static ImageObstacle seen(double distance_m, double bearing_rad) {
    ImageObstacle o;
    o.distance_m = distance_m;
    o.bearing_rad = bearing_rad;
    return o;
  }
  ObstacleModel model;
  FrameInfo frame;
  OdometryData odometry;
  JointAngles joints;
  SonarObstaclePercept sonar;
  ColorObstaclePercept color;
  FeatureObstaclePercept features;
  TrackedObstacles out;
};

/// Error models that match OracleNoise at distance_m (mean
/// |error| = 0.8 std).
SchemeErrorModels oracleNoiseModels(double distance_m) {
  SchemeErrorModels models = SchemeErrorModels::paperDefaults();
  models[Scheme::vc].distance.coefficients = {0.8 * 0.15 * distance_m};
  models[Scheme::vc].bearing->coefficients = {0.8 * 0.05};
  models[Scheme::vm].distance.coefficients = {0.8 * 0.1 * distance_m};
  models[Scheme::vm].bearing->coefficients = {0.8 * 0.03};
  return models;
}

/// VC and VM measurements with PerceptOracle's default noise: 15 % / 10 % of the distance,
/// 0.05 / 0.03 rad.
struct OracleNoise {
  explicit OracleNoise(std::uint64_t seed) : rng(seed) {}
  /// This cycle's VC and VM percepts of an obstacle at `relative` (robot frame).
  void see(Harness& h, const Eigen::Vector2d& relative) {
    const double bearing = std::atan2(relative.y(), relative.x());
    h.color.obstacles.push_back(
        Harness::seen(relative.norm() * (1.0 + 0.15 * unit(rng)), bearing + 0.05 * unit(rng)));
    h.features.obstacles.push_back(
        Harness::seen(relative.norm() * (1.0 + 0.1 * unit(rng)), bearing + 0.03 * unit(rng)));
  }
  std::mt19937_64 rng;
  std::normal_distribution<double> unit{0.0, 1.0};
};

/// Default parameters, but every track is reported from its first update.
ObstacleModelParameters reportedAfterOneUpdate() {
  ObstacleModelParameters p;
  p.min_updates = 1;
  return p;
}

TEST(ObstacleModel, AgreeingSchemesMakeOneTrack) {
  Harness h;
  for (int i = 0; i < 5; ++i) {
    h.sonar.valid = true;
    h.sonar.distance_m = 1.0;
    h.sonar.side = SonarObstaclePercept::Side::left;
    h.sonar.bearing_rad = 0.4363;
    h.color.obstacles.push_back(Harness::seen(1.1, 0.3));
    h.features.obstacles.push_back(Harness::seen(1.6, 0.31));
    h.cycle();
  }
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  const auto& o = h.out.obstacles[0];
  EXPECT_EQ(o.schemes, scheme_us | scheme_vc | scheme_vm);
  // Sonar is by far the most certain distance (6.5 cm against 17.5 and 87.4).
  EXPECT_NEAR(o.distance_m, 1.0, 0.06);
  EXPECT_NEAR(o.bearing_rad, 0.31, 0.02);  // VM carries the bearing
}

TEST(ObstacleModel, CameraStopsSonarStillSeesTheObstacle) {
  Harness h;
  for (int i = 0; i < 60; ++i) {
    h.sonar.valid = true;
    h.sonar.distance_m = 0.8;
    h.sonar.side = SonarObstaclePercept::Side::right;
    h.sonar.bearing_rad = -0.4363;
    if (i < 10) h.color.obstacles.push_back(Harness::seen(0.85, -0.2));
    h.cycle();  // after 10 cycles both cameras are silent (image_processed false)
  }
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  EXPECT_EQ(h.out.obstacles[0].schemes, scheme_us);
  EXPECT_NEAR(h.out.obstacles[0].distance_m, 0.8, 0.05);
  EXPECT_LT(h.out.obstacles[0].bearing_rad, 0.0);
}

TEST(ObstacleModel, SonarOnlyObstacleIsOnTheConeAxisWithWideTangentialUncertainty) {
  Harness h;
  for (int i = 0; i < 3; ++i) {
    h.sonar.valid = true;
    h.sonar.distance_m = 1.2;
    h.sonar.side = SonarObstaclePercept::Side::left;
    h.sonar.bearing_rad = 0.4363;
    h.cycle();
  }
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  const auto& o = h.out.obstacles[0];
  EXPECT_NEAR(o.bearing_rad, 0.4363, 1e-6);
  const Eigen::Vector2d radial = o.position_m.normalized();
  const Eigen::Vector2d tangential(-radial.y(), radial.x());
  EXPECT_GT(tangential.dot(o.position_covariance * tangential),
            20.0 * radial.dot(o.position_covariance * radial));
}

TEST(ObstacleModel, SonarEchoUpdatesOnlyTheRangeOfTheTrackInItsCone) {
  // VC saw a robot at 1.2 m, bearing 0.65 (inside the left cone, off its 0.436 axis); then only
  // the left sonar echoes, as if the robot came 0.15 m nearer. The range follows the echo and
  // the bearing stays; a position at the cone axis would have pulled the bearing there.
  auto run = [](bool range_update) {
    Harness h;
    ObstacleModelParameters p;
    p.sonar_range_update = range_update;
    h.model.setParameters(p);
    for (int i = 0; i < 10; ++i) {
      h.color.obstacles.push_back(Harness::seen(1.2, 0.65));
      h.cycle();
    }
    for (int i = 0; i < 30; ++i) {
      h.sonar.valid = true;
      h.sonar.distance_m = 1.05;  // the paper's default US model has no bias
      h.sonar.side = SonarObstaclePercept::Side::left;
      h.sonar.bearing_rad = 0.4363;
      h.sonar.left_free_m = 1.05;
      h.sonar.right_free_m = 1.5;
      h.cycle();
    }
    return h.out.obstacles;
  };
  const auto ranged = run(true);
  ASSERT_EQ(ranged.size(), 1U);
  EXPECT_NEAR(ranged[0].distance_m, 1.05, 0.02);
  EXPECT_NEAR(ranged[0].bearing_rad, 0.65, 0.03);
  const auto axis = run(false);
  ASSERT_EQ(axis.size(), 1U);
  EXPECT_LT(axis[0].bearing_rad, 0.6);
}

TEST(ObstacleModel, CameraMeasurementInSonarFreeSpaceIsDroppedAndCounted) {
  // VC claims a robot 0.4 m ahead-left where the left sonar reads nothing within its range:
  // a false detection (the sonar is the trusted near sensor). Beyond the trusted free range,
  // or when the sonar dropped out, the same measurement is kept.
  auto run = [](double vc_distance_m, double left_free_m) {
    Harness h;
    for (int i = 0; i < 5; ++i) {
      h.sonar.left_free_m = left_free_m;
      h.sonar.right_free_m = left_free_m;
      h.color.obstacles.push_back(Harness::seen(vc_distance_m, 0.2));
      h.cycle();
    }
    return std::make_pair(h.out.obstacles.size(), h.model.contradictedTotal());
  };
  const auto contradicted = run(0.4, 1.5);
  EXPECT_EQ(contradicted.first, 0U);
  EXPECT_EQ(contradicted.second, 5);
  const auto far = run(2.5, 1.5);
  EXPECT_EQ(far.first, 1U);
  EXPECT_EQ(far.second, 0);
  const auto dropout = run(0.4, 0.0);
  EXPECT_EQ(dropout.first, 1U);
  EXPECT_EQ(dropout.second, 0);
}

TEST(ObstacleModel, TheSonarConesAreAsWideAsThePerceptSays) {
  // Both cones read empty to 1.5 m. A VC robot at 0.8 m straight ahead lies 0.44 rad from each
  // axis: inside cones of +-30 deg (contradicted, dropped), outside cones of +-11 deg (kept).
  auto run = [](double cone_half_width_rad) {
    Harness h;
    for (int i = 0; i < 5; ++i) {
      h.sonar.left_free_m = 1.5;
      h.sonar.right_free_m = 1.5;
      h.sonar.cone_half_width_rad = cone_half_width_rad;
      h.color.obstacles.push_back(Harness::seen(0.8, 0.0));
      h.cycle();
    }
    return h.model.contradictedTotal();
  };
  EXPECT_EQ(run(0.5236), 5);
  EXPECT_EQ(run(0.2), 0);
}

TEST(ObstacleModel, CameraMeasurementBehindTheSonarEchoIsKept) {
  // The left sonar's first echo is at 0.9 m: a VC robot at 1.0 m (its surface at the echo)
  // agrees, it is not contradicted; one at 0.3 m in front of the echo is.
  auto tracks = [](double vc_distance_m) {
    Harness h;
    for (int i = 0; i < 5; ++i) {
      h.sonar.valid = true;
      h.sonar.distance_m = 0.9;
      h.sonar.side = SonarObstaclePercept::Side::left;
      h.sonar.bearing_rad = 0.4363;
      h.sonar.left_free_m = 0.9;
      h.sonar.right_free_m = 1.5;
      h.color.obstacles.push_back(Harness::seen(vc_distance_m, 0.45));
      h.cycle();
    }
    return h.model.contradictedTotal();
  };
  EXPECT_EQ(tracks(1.0), 0);
  EXPECT_EQ(tracks(0.3), 5);
}

TEST(ObstacleModel, DuplicateTracksOfOneRobotAreMerged) {
  // The colour scheme splits one robot into two detections 0.12 m apart (head and body, say):
  // robots cannot overlap, so it is one obstacle.
  Harness h;
  for (int i = 0; i < 8; ++i) {
    h.color.obstacles.push_back(Harness::seen(1.5, 0.10));
    h.color.obstacles.push_back(Harness::seen(1.5, 0.18));
    h.cycle();
  }
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  EXPECT_GT(h.model.mergedTotal(), 0);
}

TEST(ObstacleModel, CameraOnlyTrackHiddenBehindANearerOneIsMergedIntoIt) {
  // Sonar and VC put a robot at 1.0 m; VM reports one at the same bearing at 1.9 m, where the
  // camera cannot see past the nearer robot: VM's distance is wrong, the obstacle is one.
  Harness h;
  for (int i = 0; i < 8; ++i) {
    h.sonar.valid = true;
    h.sonar.distance_m = 1.0;
    h.sonar.side = SonarObstaclePercept::Side::left;
    h.sonar.bearing_rad = 0.4363;
    h.color.obstacles.push_back(Harness::seen(1.0, 0.20));
    h.features.obstacles.push_back(Harness::seen(3.2, 0.22));
    h.cycle();
  }
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  EXPECT_NEAR(h.out.obstacles[0].distance_m, 1.0, 0.1);
}

TEST(ObstacleModel, FalseDetectionsInFrontDoNotSwallowARobotTheCameraStillSees) {
  // VC has tracked a robot at 2.5 m for 2 s; then it also reports a false detection at 0.6 m at
  // the same bearing. The robot is still measured every frame: it is not hidden.
  Harness h;
  for (int i = 0; i < 60; ++i) {
    h.color.obstacles.push_back(Harness::seen(2.5, 0.30));
    h.cycle();
  }
  for (int i = 0; i < 15; ++i) {
    h.color.obstacles.push_back(Harness::seen(2.5, 0.30));
    h.color.obstacles.push_back(Harness::seen(0.6, 0.31));
    h.cycle();
  }
  ASSERT_EQ(h.out.obstacles.size(), 2U);
  const auto far = std::max_element(h.out.obstacles.begin(), h.out.obstacles.end(),
                                    [](const TrackedObstacle& a, const TrackedObstacle& b) {
                                      return a.distance_m < b.distance_m;
                                    });
  EXPECT_NEAR(far->distance_m, 2.5, 0.1);
  EXPECT_GE(far->updates, 75);
  // Once the camera stops measuring the robot behind the nearer track, it is taken as hidden
  // and merged, as before.
  h.color.obstacles.push_back(Harness::seen(0.6, 0.31));
  h.cycle();
  EXPECT_EQ(h.out.obstacles.size(), 1U);
  EXPECT_NEAR(h.out.obstacles.front().distance_m, 0.6, 0.1);
}

TEST(ObstacleModel, RobotsSideBySideStayTwoTracks) {
  Harness h;
  for (int i = 0; i < 8; ++i) {
    h.color.obstacles.push_back(Harness::seen(1.5, 0.2));
    h.color.obstacles.push_back(Harness::seen(1.5, -0.2));  // 0.6 m apart
    h.color.obstacles.push_back(Harness::seen(3.0, 0.0));   // visible between and behind them
    h.cycle();
  }
  EXPECT_EQ(h.out.obstacles.size(), 3U);
  EXPECT_EQ(h.model.mergedTotal(), 0);
}

TEST(ObstacleModel, TwoRobotsTouchingStayTwoTracksUnderTheMergeGate) {
  // Two robots side by side at 0.8 m, centres 0.27 m apart (nearer than merge_distance_m: they
  // touch), each measured by VM and VC with PerceptOracle's noise. Their tracks are sharp
  // across the bearing, so the difference is far outside their covariances: two obstacles.
  const auto touching = [](double merge_gate) {
    Harness h;
    h.model.setErrorModels(oracleNoiseModels(0.8));
    ObstacleModelParameters p = h.model.parameters();
    p.merge_gate = merge_gate;
    h.model.setParameters(p);
    OracleNoise noise(7);
    const double half_angle = std::asin(0.135 / 0.8);
    for (int i = 0; i < 30; ++i) {
      noise.see(h, 0.8 * Eigen::Vector2d(std::cos(half_angle), std::sin(half_angle)));
      noise.see(h, 0.8 * Eigen::Vector2d(std::cos(half_angle), -std::sin(half_angle)));
      h.cycle();
    }
    return h.out.obstacles.size();
  };
  EXPECT_EQ(touching(9.21), 2U);
  // Distance alone (the gate off) takes them for one robot seen twice.
  EXPECT_EQ(touching(0.0), 1U);
}

/// Tracks left after 30 cycles of two VC detections (distance, bearing) each, VC claiming
/// claimed_error_m and 0.001 rad. No track is ever confirmed, so only the merge gate (with
/// merge_extent_std_m) may join them: the occlusion rule is out.
std::size_t tracksOfTwoVcDetections(double claimed_error_m, double merge_extent_std_m,
                                    const std::pair<double, double>& first,
                                    const std::pair<double, double>& second) {
  Harness h;
  SchemeErrorModels models = SchemeErrorModels::paperDefaults();
  models[Scheme::vc].distance.coefficients = {claimed_error_m};
  models[Scheme::vc].bearing->coefficients = {0.001};
  h.model.setErrorModels(models);
  ObstacleModelParameters p = h.model.parameters();
  p.confirmed_updates = 1000;
  p.merge_extent_std_m = merge_extent_std_m;
  h.model.setParameters(p);
  for (int i = 0; i < 30; ++i) {
    h.color.obstacles.push_back(Harness::seen(first.first, first.second));
    h.color.obstacles.push_back(Harness::seen(second.first, second.second));
    h.cycle();
  }
  return h.out.obstacles.size();
}

TEST(ObstacleModel, TheMergeGateAllowsForWhereOnTheBodyEachDetectionFalls) {
  // Two sharp VC detections (5 mm claimed) 10 cm apart across the bearing at 1.5 m, head and
  // body, say. With merge_extent_std_m 0.04 they are one robot; without it the sharp tracks
  // stay two.
  const double half = std::asin(0.05 / 1.5);
  EXPECT_EQ(tracksOfTwoVcDetections(0.005, 0.04, {1.5, half}, {1.5, -half}), 1U);
  EXPECT_EQ(tracksOfTwoVcDetections(0.005, 0.0, {1.5, half}, {1.5, -half}), 2U);
}

TEST(ObstacleModel, TheMergeGateAllowsForEachTracksExpectedErrorAlongItsBearing) {
  // A scheme's distance error persists (a biased size in the image): two VC detections of one
  // robot on one bearing, 0.28 m apart at 1.5 m, repeated until both filters are sharp. With
  // 5 cm expected error each track may lie that far off along its bearing, so they are one
  // robot; claiming 1 cm they are two.
  const double extent = ObstacleModelParameters{}.merge_extent_std_m;
  EXPECT_EQ(tracksOfTwoVcDetections(0.05, extent, {1.5, 0.2}, {1.78, 0.2}), 1U);
  EXPECT_EQ(tracksOfTwoVcDetections(0.01, extent, {1.5, 0.2}, {1.78, 0.2}), 2U);
}

TEST(ObstacleModel, BadMergeParametersAreNamedAtStart) {
  const ModuleContext context;
  const auto message = [&](double merge_gate, double extent) -> std::string {
    ObstacleModel model;
    ObstacleModelParameters p;
    p.error_models_file.clear();  // the paper's error models: no file needed
    p.merge_gate = merge_gate;
    p.merge_extent_std_m = extent;
    model.setParameters(p);
    try {
      model.start(context);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message(9.21, 0.04), "");
  EXPECT_NE(message(-1.0, 0.04).find("ObstacleModel merge_gate: -1"), std::string::npos);
  EXPECT_NE(message(9.21, std::numeric_limits<double>::quiet_NaN()).find("merge_extent_std_m"),
            std::string::npos);
}

TEST(ObstacleModel, StaleTracksAreRemoved) {
  Harness h;
  for (int i = 0; i < 5; ++i) {
    h.features.obstacles.push_back(Harness::seen(2.5, 0.1));
    h.cycle();
  }
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  const double stale = h.model.parameters().stale_time_s;
  const int silent_cycles = static_cast<int>(stale / h.frame.cycle_time_s);
  // The camera looks at the place and processes its images, and sees nothing there.
  auto silent = [&h] {
    h.features.image_processed = true;
    h.cycle();
  };
  for (int i = 0; i < silent_cycles - 2; ++i) silent();
  EXPECT_EQ(h.out.obstacles.size(), 1U) << "kept while younger than stale_time_s";
  for (int i = 0; i < 4; ++i) silent();
  EXPECT_TRUE(h.out.obstacles.empty());
}

/// Tracks left after VM saw a robot at `distance_m` (bearing 0.1, in the camera's view) for five
/// cycles and then nothing for `silent_s`, in cycles with or without a processed image.
std::size_t tracksAfterSilence(const ObstacleModelParameters& p, double distance_m,
                               bool image_processed, double silent_s) {
  Harness h;
  h.model.setParameters(p);
  for (int i = 0; i < 5; ++i) {
    h.features.obstacles.push_back(Harness::seen(distance_m, 0.1));
    h.cycle();
  }
  for (int i = 0; i < static_cast<int>(silent_s / h.frame.cycle_time_s); ++i) {
    h.features.image_processed = image_processed;
    h.color.image_processed = image_processed;
    h.cycle();
  }
  return h.out.obstacles.size();
}

TEST(ObstacleModel, TrackIsNotMissedWhileNoImageIsProcessed) {
  // A camera that delivers no image (stopped, or not configured) cannot miss a track: it is
  // kept until unobserved_stale_time_s, not removed after stale_time_s.
  const ObstacleModelParameters p;
  const double between = 0.5 * (p.stale_time_s + p.unobserved_stale_time_s);
  EXPECT_EQ(tracksAfterSilence(p, 2.5, true, between), 0U) << "seen to be gone";
  EXPECT_EQ(tracksAfterSilence(p, 2.5, false, between), 1U) << "not looked at by a working camera";
  EXPECT_EQ(tracksAfterSilence(p, 2.5, false, p.unobserved_stale_time_s + 0.1), 0U);
}

TEST(ObstacleModel, TrackTooNearForTheCameraIsNotMissedByIt) {
  // A robot 0.4 m away in the camera's view, seen, then not detected (cut off by the image's
  // edges) in processed images: nearer than camera_min_range_m the camera cannot miss it.
  ObstacleModelParameters near;
  near.camera_min_range_m = 0.45;
  ObstacleModelParameters anywhere;
  anywhere.camera_min_range_m = 0.0;
  const double between = 0.5 * (near.stale_time_s + near.unobserved_stale_time_s);
  EXPECT_EQ(tracksAfterSilence(near, 0.4, true, between), 1U) << "too near to be missed";
  EXPECT_EQ(tracksAfterSilence(anywhere, 0.4, true, between), 0U)
      << "a camera that sees at any distance missed it";
  EXPECT_EQ(tracksAfterSilence(near, 0.4, true, near.unobserved_stale_time_s + 0.1), 0U);
}

TEST(ObstacleModel, TrackThatMayBeTooNearForTheCameraIsNotMissedByIt) {
  // A robot tracked 0.5 m away, just beyond camera_min_range_m, but with a few centimetres of
  // radial std: it may be nearer than the camera sees. With camera_near_edge_sigmas the camera
  // misses it only if that many stds of it lie beyond the near edge; a far track still goes.
  ObstacleModelParameters mean_only;
  mean_only.camera_min_range_m = 0.45;
  ObstacleModelParameters margin = mean_only;
  margin.camera_near_edge_sigmas = 2.0;
  const double between = 0.5 * (margin.stale_time_s + margin.unobserved_stale_time_s);
  EXPECT_EQ(tracksAfterSilence(mean_only, 0.5, true, between), 0U) << "its mean is in view";
  EXPECT_EQ(tracksAfterSilence(margin, 0.5, true, between), 1U) << "it may be too near";
  EXPECT_EQ(tracksAfterSilence(margin, 2.5, true, between), 0U) << "far: clearly in view";
  EXPECT_EQ(tracksAfterSilence(margin, 0.5, true, margin.unobserved_stale_time_s + 0.1), 0U);
}

TEST(ObstacleModel, UnseenTrackNearTheRobotIsRememberedLonger) {
  // Out of every sensor's view (no image processed), a track within near_memory_distance_m is
  // predicted for near_unobserved_stale_time_s, a farther one for unobserved_stale_time_s.
  ObstacleModelParameters p;
  p.unobserved_stale_time_s = 1.5;
  p.near_memory_distance_m = 0.8;
  p.near_unobserved_stale_time_s = 5.0;
  EXPECT_EQ(tracksAfterSilence(p, 0.6, false, 3.0), 1U) << "near: still remembered";
  EXPECT_EQ(tracksAfterSilence(p, 2.5, false, 3.0), 0U) << "far: forgotten after 1.5 s";
  EXPECT_EQ(tracksAfterSilence(p, 0.6, false, 5.2), 0U) << "near: forgotten after 5 s";
  ObstacleModelParameters off = p;
  off.near_memory_distance_m = 0.0;
  EXPECT_EQ(tracksAfterSilence(off, 0.6, false, 3.0), 0U) << "no near zone: 1.5 s for all";
}

TEST(ObstacleModel, TrackBeyondTheSonarEchoIsNotMissedByTheSonar) {
  // A robot at 1.0 m in the left cone, seen by the camera, which then looks away. The sonar
  // reports only each cone's first echo: behind a nearer robot at 0.4 m (its own track, which
  // the echo keeps updating) it does not see the farther one, so that track stays; in an
  // empty cone it would have seen it and it goes.
  auto kept = [](bool nearer_robot) {
    Harness h;
    // While the camera sees the far robot, the empty cone's readings are dropouts (nothing
    // known; else its free space would contradict the camera).
    auto sonar = [&h, nearer_robot](bool camera_sees) {
      h.sonar.valid = nearer_robot;
      h.sonar.side = SonarObstaclePercept::Side::left;
      h.sonar.bearing_rad = h.sonar.left_axis_rad;
      h.sonar.distance_m = 0.4;
      h.sonar.left_free_m = nearer_robot ? 0.4 : (camera_sees ? 0.0 : 1.5);
      h.sonar.right_free_m = 1.5;
    };
    for (int i = 0; i < 5; ++i) {
      h.color.image_processed = true;  // VC: its error keeps it apart from the echo
      h.color.obstacles.push_back(Harness::seen(1.0, 0.4));
      sonar(true);
      h.cycle();
    }
    auto far_id = [&h]() -> int {
      for (const auto& o : h.out.obstacles)
        if (o.distance_m > 0.7) return o.id;
      return -1;
    };
    const int id = far_id();
    EXPECT_GE(id, 0);
    h.joints.head_yaw_rad = -1.5;
    const ObstacleModelParameters p;
    const double between = 0.5 * (p.stale_time_s + p.unobserved_stale_time_s);
    for (int i = 0; i < static_cast<int>(between / h.frame.cycle_time_s); ++i) {
      h.color.image_processed = true;
      sonar(false);
      h.cycle();
    }
    return id >= 0 && far_id() == id;
  };
  EXPECT_TRUE(kept(true)) << "hidden behind the nearer echo";
  EXPECT_FALSE(kept(false)) << "the empty cone saw that it is gone";
}

TEST(ObstacleModel, TrackOutOfViewIsKeptWhenTheHeadReturnsToIt) {
  // An obstacle beside the robot, beyond the sonar: the head looks away for longer than
  // stale_time_s but shorter than unobserved_stale_time_s, then back, and sees it again. Out
  // of view is not missed: the same track goes on.
  Harness h;
  ObstacleModelParameters p;
  p.stale_time_s = 0.5;
  p.unobserved_stale_time_s = 1.5;
  h.model.setParameters(p);
  for (int i = 0; i < 10; ++i) {
    h.features.obstacles.push_back(Harness::seen(2.0, 0.1));
    h.cycle();
  }
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  const int id = h.out.obstacles[0].id;
  h.joints.head_yaw_rad = 1.5;
  for (int i = 0; i < 30; ++i) h.cycle();  // 1 s away
  h.joints.head_yaw_rad = 0.0;
  h.features.obstacles.push_back(Harness::seen(2.0, 0.1));
  h.cycle();
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  EXPECT_EQ(h.out.obstacles[0].id, id);
  EXPECT_EQ(h.out.obstacles[0].updates, 11);
}

TEST(ObstacleModel, ReportsHowLongEachDirectionWentUnlookedAt) {
  // The camera looks where the head points (when it processes an image), each sonar cone
  // where it reads; behind the robot nothing looks.
  Harness h;
  h.joints.head_yaw_rad = 1.2;  // head turned left
  h.color.image_processed = true;
  h.sonar.left_free_m = 1.5;  // left cone read, right cone dropped out
  h.sonar.right_free_m = 0.0;
  h.cycle();
  const auto ages = [&](double bearing_rad) {
    const auto& a = h.out.direction_unseen_s;
    return a[static_cast<std::size_t>(directionSector(bearing_rad, static_cast<int>(a.size())))];
  };
  const ObstacleModelParameters p;
  ASSERT_EQ(h.out.direction_unseen_s.size(), static_cast<std::size_t>(p.direction_sectors));
  EXPECT_EQ(ages(1.2), 0.0);                         // the camera
  EXPECT_EQ(ages(0.44), 0.0);                        // the left cone
  EXPECT_EQ(ages(-0.44), p.direction_unseen_cap_s);  // the right cone read nothing
  EXPECT_EQ(ages(3.0), p.direction_unseen_cap_s);    // behind
  for (int i = 0; i < 30; ++i) h.cycle();            // one second without an image or a reading
  EXPECT_NEAR(ages(1.2), 30 * h.frame.cycle_time_s, 1e-9);
  // The robot turns left by 1.2 rad: what the camera saw is straight ahead now.
  h.odometry.pose.rotation_rad = 1.2;
  h.cycle();
  EXPECT_NEAR(ages(0.0), 31 * h.frame.cycle_time_s, 1e-9);
  EXPECT_EQ(ages(1.2), p.direction_unseen_cap_s);
}

TEST(ObstacleModel, NoDirectionsAreReportedWhenSwitchedOff) {
  Harness h;
  ObstacleModelParameters p;
  p.direction_sectors = 0;
  h.model.setParameters(p);
  h.color.image_processed = true;
  h.cycle();
  EXPECT_TRUE(h.out.direction_unseen_s.empty());
}

TEST(ObstacleModel, BadMeasurementsAreDroppedAndCounted) {
  Harness h;
  h.features.obstacles.push_back(Harness::seen(std::nan(""), 0.1));
  h.features.obstacles.push_back(Harness::seen(-1.0, 0.1));
  h.color.obstacles.push_back(Harness::seen(1.0, std::numeric_limits<double>::infinity()));
  h.color.obstacles.push_back(Harness::seen(1.0, 0.2));
  h.cycle();
  EXPECT_EQ(h.out.dropped_measurements, 3);
  EXPECT_EQ(h.model.lastMeasurements().size(), 1U);
  h.color.obstacles.push_back(Harness::seen(1.0, 0.2));
  h.sonar.valid = true;
  h.sonar.distance_m = std::nan("");
  h.cycle();
  EXPECT_EQ(h.out.dropped_measurements, 1);
  EXPECT_EQ(h.out.dropped_total, 4);
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  EXPECT_TRUE(std::isfinite(h.out.obstacles[0].distance_m));
}

TEST(ObstacleModel, AnUpperBoundDistanceIsTakenAsUniformUpToTheBound) {
  Harness h;
  h.model.setParameters(reportedAfterOneUpdate());
  SchemeErrorModels models = SchemeErrorModels::paperDefaults();
  models[Scheme::vc].distance.offset = -0.1;  // estimates are 10 cm short
  h.model.setErrorModels(models);
  ImageObstacle beside = Harness::seen(0.9, 1.1);
  beside.distance_is_upper_bound = true;
  h.color.obstacles.push_back(beside);
  h.cycle();
  ASSERT_EQ(h.model.lastMeasurements().size(), 1U);
  const SchemeMeasurement& m = h.model.lastMeasurements()[0];
  // Uniform between touching (0.3 m) and the bound: mean 0.6 m, mean absolute error 0.15 m;
  // no learned bias, which describes estimates, is removed.
  EXPECT_DOUBLE_EQ(m.distance_m, 0.6);
  EXPECT_DOUBLE_EQ(m.distance_error_m, 0.15);
  EXPECT_DOUBLE_EQ(m.bearing_rad, 1.1);
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  EXPECT_NEAR(h.out.obstacles[0].distance_m, 0.6, 1e-9);
}

TEST(ObstacleModel, ASonarReadingFromTheBlindZoneIsABoundOnTheCentreDistance) {
  // The sonar reads the nearest surface; the learned offset (-0.19 m) takes a reading to the
  // obstacle's centre. At the blind zone's edge (0.2 m) the obstacle is anywhere between
  // touching (0.3 m) and 0.39 m, not at 0.39 m.
  auto measured = [](bool bound) {
    Harness h;
    SchemeErrorModels models = SchemeErrorModels::paperDefaults();
    models[Scheme::us].distance.offset = -0.19;
    h.model.setErrorModels(models);
    h.sonar.valid = true;
    h.sonar.distance_m = 0.2;
    h.sonar.distance_is_upper_bound = bound;
    h.sonar.side = SonarObstaclePercept::Side::both;
    h.sonar.bearing_rad = 0.0;
    h.cycle();
    EXPECT_EQ(h.model.lastMeasurements().size(), 1U);
    return h.model.lastMeasurements().empty() ? SchemeMeasurement{} : h.model.lastMeasurements()[0];
  };
  const SchemeMeasurement bound = measured(true);
  EXPECT_NEAR(bound.distance_m, 0.345, 1e-9);
  EXPECT_NEAR(bound.distance_error_m, 0.0225, 1e-9);
  EXPECT_NEAR(measured(false).distance_m, 0.39, 1e-9);
}

TEST(ObstacleModel, AnUpperBoundDoesNotPullANearTrackOutwardsAsAnEstimateWould) {
  // A robot 0.4 m beside the camera, tracked; then only VC sees it, cut off by the image's
  // edges, reporting 0.8 m. As an estimate that drags the track out; as a bound it barely does.
  auto run = [](bool bound) {
    Harness h;
    for (int i = 0; i < 10; ++i) {
      h.features.obstacles.push_back(Harness::seen(0.4, 1.2));
      h.cycle();
    }
    for (int i = 0; i < 10; ++i) {
      ImageObstacle cut = Harness::seen(0.8, 1.2);
      cut.distance_is_upper_bound = bound;
      h.color.obstacles.push_back(cut);
      h.cycle();
    }
    EXPECT_EQ(h.out.obstacles.size(), 1U);
    return h.out.obstacles.empty() ? 0.0 : h.out.obstacles[0].distance_m;
  };
  const double as_bound = run(true);
  const double as_estimate = run(false);
  EXPECT_LT(as_bound, 0.6);
  EXPECT_GT(as_estimate, 0.65);
}

TEST(ObstacleModel, DisagreeingSchemesAreNotGrouped) {
  Harness h;
  h.model.setParameters(reportedAfterOneUpdate());
  h.color.obstacles.push_back(Harness::seen(1.0, 0.3));
  h.features.obstacles.push_back(Harness::seen(3.5, -0.3));
  h.cycle();
  EXPECT_EQ(h.out.obstacles.size(), 2U);
}

TEST(ObstacleModel, RobotMotionMovesTracksInRobotFrame) {
  Harness h;
  for (int i = 0; i < 3; ++i) {
    h.color.obstacles.push_back(Harness::seen(1.0, 0.0));
    h.cycle();
  }
  h.odometry.pose.translation_m = {0.3, 0.0};
  h.cycle();  // no measurement: prediction only
  ASSERT_EQ(h.out.obstacles.size(), 1U);
  EXPECT_NEAR(h.out.obstacles[0].position_m.x(), 0.7, 0.02);
}

TEST(ObstacleModel, TemporalCuesCorrectNoisyVmDistanceOfStillObstacle) {
  // The robot walks at 0.2 m/s; a still obstacle at (3, 1) is seen by VM only, with exact
  // bearings and distance errors of +-0.9 m. Eq. 4 recovers the distance from the bearings.
  auto run = [](bool temporal) {
    Harness h;
    ObstacleModelParameters p;
    p.temporal_cues = temporal;
    p.assumed_velocity_std_mps = 0.0;  // the obstacle is assumed still until bootstrapped
    h.model.setParameters(p);
    SchemeErrorModels models = SchemeErrorModels::paperDefaults();
    models[Scheme::vm].bearing->coefficients = {0.002};  // bearings are exact here
    h.model.setErrorModels(models);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 0.9);
    const Eigen::Vector2d obstacle(3.0, 1.0);
    double error_sum = 0.0;
    int counted = 0;
    for (int i = 0; i < 150; ++i) {
      h.odometry.pose.translation_m = {0.2 * h.frame.time_s, 0.0};
      const Eigen::Vector2d rel = inverseTransformPoint(h.odometry.pose, obstacle);
      h.features.obstacles.push_back(
          Harness::seen(std::max(0.3, rel.norm() + noise(rng)), std::atan2(rel.y(), rel.x())));
      h.cycle();
      if (i >= 90 && h.out.obstacles.size() == 1U) {
        error_sum += std::abs(h.out.obstacles[0].distance_m - rel.norm());
        ++counted;
      }
    }
    EXPECT_EQ(counted, 60);
    return error_sum / counted;
  };
  const double without = run(false);
  const double with = run(true);
  EXPECT_LT(with, 0.1);
  EXPECT_LT(with * 3.0, without);
}

TEST(ObstacleModel, AssumingAWalkerStillCorruptsItsDistanceTheFiltersMotionDoesNot) {
  // The robot walks at 0.2 m/s; a walker crosses its path 1 m ahead at 0.15 m/s, seen by VC
  // and VM with the oracle's noise. Eq. 4 with the walker assumed still until the fixes give
  // a velocity (the paper's assumption) takes the walker's own motion for parallax; with the
  // filter's velocity and its uncertainty (temporal_motion_from_filter) the cue does no harm.
  enum class Cue { none, assumed_still, filter_motion };
  auto run = [](Cue cue) {
    Harness h;
    ObstacleModelParameters p;
    p.temporal_cues = cue != Cue::none;
    p.temporal_motion_from_filter = cue == Cue::filter_motion;
    p.acceleration_std_mps2 = 0.05;
    h.model.setParameters(p);
    h.model.setErrorModels(oracleNoiseModels(0.8));
    OracleNoise camera(5);
    double error_sum = 0.0;
    int counted = 0;
    for (int i = 0; i < 180; ++i) {
      const double t = h.frame.time_s;
      h.odometry.pose.translation_m = {0.2 * t, 0.0};
      const Eigen::Vector2d walker(1.0, -0.9 + 0.15 * t);
      const Eigen::Vector2d rel = inverseTransformPoint(h.odometry.pose, walker);
      camera.see(h, rel);
      h.cycle();
      if (i >= 60 && h.out.obstacles.size() == 1U) {
        error_sum += (h.out.obstacles[0].position_m - rel).norm();
        ++counted;
      }
    }
    EXPECT_EQ(counted, 120);
    return error_sum / counted;
  };
  const double filter_alone = run(Cue::none);
  const double assumed_still = run(Cue::assumed_still);
  const double filter_motion = run(Cue::filter_motion);
  EXPECT_GT(assumed_still, 3.0 * filter_alone);
  EXPECT_LT(filter_motion, 1.1 * filter_alone);
}

TEST(ObstacleModel, TurningInPlaceWithStillObstacleCreatesNoVelocity) {
  // The robot turns on the spot at 0.7 rad/s for 12 s; its body sways on a 5 cm circle and
  // creeps forward at 8 cm/s (as a NAO turning in place does), and odometry overstates every
  // rotation by 3 %. A still obstacle at (2.5, 0.8) is seen by VC and VM with the oracle's
  // noise whenever it is within +-0.42 rad of the head, which follows it within its joint
  // limit. The bearings' parallax is then mostly noise and odometry error: Eq. 4 must not turn
  // it into a velocity (the phantom tracks of docs/results-navigation.md).
  struct Outcome {
    int reported = 0;
    double max_speed = 0.0;
    double max_significance = 0.0;  ///< |v| / (its std along the major axis)
    double max_position_error = 0.0;
  };
  auto run = [](bool temporal) {
    Harness h;
    ObstacleModelParameters p;
    p.temporal_cues = temporal;
    h.model.setParameters(p);
    h.model.setErrorModels(oracleNoiseModels(2.6));
    OracleNoise camera(11);
    const Eigen::Vector2d obstacle(2.5, 0.8);
    double odometry_heading = 0.0;
    Eigen::Vector2d odometry_position = Eigen::Vector2d::Zero();
    Pose2D previous_truth;
    Outcome outcome;
    for (int i = 0; i < 360; ++i) {
      const double t = h.frame.time_s;
      Pose2D truth;
      truth.rotation_rad = 0.7 * t;
      truth.translation_m = Eigen::Vector2d(0.08 * t, 0.0) +
                            0.05 * Eigen::Vector2d(std::cos(6.0 * t) - 1.0, std::sin(6.0 * t));
      // Odometry integrates the true step with a 3 % rotation scale error.
      const Pose2D step = relative(previous_truth, truth);
      odometry_position += Eigen::Rotation2Dd(odometry_heading) * step.translation_m;
      odometry_heading += 1.03 * step.rotation_rad;
      previous_truth = truth;
      h.odometry.pose.translation_m = odometry_position;
      h.odometry.pose.rotation_rad = odometry_heading;
      const Eigen::Vector2d rel = inverseTransformPoint(truth, obstacle);
      const double bearing = std::atan2(rel.y(), rel.x());
      h.joints.head_yaw_rad = std::clamp(bearing, -2.08, 2.08);
      if (std::abs(bearing - h.joints.head_yaw_rad) < 0.42) camera.see(h, rel);
      h.cycle();
      for (const auto& o : h.out.obstacles) {
        ++outcome.reported;
        const double speed = o.velocity_mps.norm();
        const double speed_std = std::sqrt(std::max(
            o.velocity_covariance.selfadjointView<Eigen::Lower>().eigenvalues().maxCoeff(), 1e-12));
        outcome.max_speed = std::max(outcome.max_speed, speed);
        outcome.max_significance = std::max(outcome.max_significance, speed / speed_std);
        outcome.max_position_error =
            std::max(outcome.max_position_error, (o.position_m - rel).norm());
      }
    }
    return outcome;
  };
  const Outcome without = run(false);
  const Outcome with = run(true);
  EXPECT_GT(with.reported, 300);
  EXPECT_LT(with.reported, 400) << "one track, no duplicates";
  // The tracker's own velocity is noise the size of its std; Eq. 4 adds nothing to it.
  EXPECT_LT(with.max_significance, 2.5) << "a still obstacle got a confident velocity";
  EXPECT_LE(with.max_speed, without.max_speed + 0.02) << "the temporal cues made a velocity";
  EXPECT_LT(with.max_speed, 0.4);
  EXPECT_LT(with.max_position_error, 1.0);
}

}  // namespace
}  // namespace cuefusion
