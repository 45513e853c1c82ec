#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <string>
#include <vector>

#include "Framework/Error.h"
#include "Modules/Infrastructure/PerceptOracle/PerceptOracle.h"
#include "Tests/Support/TruthObstacles.h"

namespace cuefusion {
namespace {

using test::truthRobotAt;

struct Oracle {
  GroundTruth truth;
  JointAngles joints;
  PerceptOracle module;
  explicit Oracle(const PerceptOracleParameters& p) {
    module.setParameters(p);
    module.truth.bind(truth);
    module.joints.bind(joints);
    module.start(ModuleContext{});
    truth.valid = true;
  }
};

PerceptOracleParameters exact() {
  PerceptOracleParameters p;
  for (auto* s : {&p.color, &p.feature, &p.sonar}) {
    s->detection_rate = 1.0;
    s->false_positive_rate = 0.0;
    s->distance_noise = 0.0;
    s->bearing_noise_rad = 0.0;
  }
  return p;
}

TEST(PerceptOracle, ReportsVisibleRobotsExactlyWithoutNoise) {
  Oracle o(exact());
  o.truth.obstacles = {truthRobotAt(1, 1.5, 0.1), truthRobotAt(2, 1.0, 1.2),
                       truthRobotAt(3, 3.0, -0.2)};
  ColorObstaclePercept color;
  o.module.update(color);
  ASSERT_EQ(color.obstacles.size(), 1U);  // robot 2 is outside the FOV, robot 3 beyond 2 m
  EXPECT_DOUBLE_EQ(color.obstacles[0].distance_m, 1.5);
  EXPECT_DOUBLE_EQ(color.obstacles[0].bearing_rad, 0.1);
  FeatureObstaclePercept feature;
  o.module.update(feature);
  EXPECT_EQ(feature.obstacles.size(), 2U);  // VM reaches 4 m
  EXPECT_TRUE(feature.image_processed);
  o.joints.head_yaw_rad = 1.2;  // turning the head brings robot 2 into view
  ColorObstaclePercept turned;
  o.module.update(turned);
  ASSERT_EQ(turned.obstacles.size(), 1U);
  EXPECT_DOUBLE_EQ(turned.obstacles[0].distance_m, 1.0);
}

TEST(PerceptOracle, CameraSchemesMissRobotsNearerThanTheirMinimumRange) {
  PerceptOracleParameters p = exact();
  EXPECT_DOUBLE_EQ(p.color.min_range_m, 0.45);  // by default as blind as the rendered camera
  EXPECT_DOUBLE_EQ(p.feature.min_range_m, 0.45);
  p.feature.min_range_m = 0.0;
  Oracle o(p);
  o.truth.obstacles = {truthRobotAt(1, 0.4, 0.1), truthRobotAt(2, 0.5, -0.1)};
  ColorObstaclePercept color;
  o.module.update(color);
  ASSERT_EQ(color.obstacles.size(), 1U);  // the robot 0.4 m away is too near
  EXPECT_DOUBLE_EQ(color.obstacles[0].distance_m, 0.5);
  FeatureObstaclePercept feature;
  o.module.update(feature);
  EXPECT_EQ(feature.obstacles.size(), 2U);  // 0: any distance
}

TEST(PerceptOracle, DetectionRateAndNoiseAreStatisticallyRight) {
  PerceptOracleParameters p = exact();
  p.feature.detection_rate = 0.6;
  p.feature.distance_noise = 0.1;
  Oracle o(p);
  o.truth.obstacles = {truthRobotAt(1, 2.0, 0.0)};
  int detections = 0;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    FeatureObstaclePercept out;
    o.module.update(out);
    if (out.obstacles.empty()) continue;
    ++detections;
    const double e = out.obstacles[0].distance_m / 2.0 - 1.0;
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(detections / 2000.0, 0.6, 0.04);
  EXPECT_NEAR(sum / detections, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / detections), 0.1, 0.01);
}

TEST(PerceptOracle, DetectionRateFollowsItsDistanceKnots) {
  OracleSchemeParameters knots;
  knots.detection_rate_by_distance = {{0.4, 0.2}, {0.8, 0.9}, {2.0, 0.5}};
  EXPECT_DOUBLE_EQ(knots.detectionRateAt(0.1), 0.2);  // held before the first knot
  EXPECT_DOUBLE_EQ(knots.detectionRateAt(0.6), 0.55);
  EXPECT_DOUBLE_EQ(knots.detectionRateAt(0.8), 0.9);
  EXPECT_DOUBLE_EQ(knots.detectionRateAt(1.4), 0.7);
  EXPECT_DOUBLE_EQ(knots.detectionRateAt(3.0), 0.5);                     // and beyond the last
  EXPECT_DOUBLE_EQ(OracleSchemeParameters{}.detectionRateAt(3.0), 0.9);  // no knots: the rate

  PerceptOracleParameters p = exact();
  p.color.min_range_m = 0.0;
  p.color.detection_rate_by_distance = {{0.4, 0.2}, {0.8, 0.9}};
  Oracle o(p);
  o.truth.obstacles = {truthRobotAt(1, 0.4, 0.0), truthRobotAt(2, 1.5, 0.2)};
  int near = 0;
  int far = 0;
  for (int cycle = 0; cycle < 4000; ++cycle) {
    ColorObstaclePercept out;
    o.module.update(out);
    for (const auto& percept : out.obstacles) (percept.distance_m < 1.0 ? near : far)++;
  }
  EXPECT_NEAR(near / 4000.0, 0.2, 0.02);
  EXPECT_NEAR(far / 4000.0, 0.9, 0.02);
}

TEST(PerceptOracle, ARobotBehindANearerOneIsReportedAtTheHiddenRate) {
  // Robot 2 is behind robot 1 (1 m away, 0.15 m radius: 0.1506 rad of half-width); robot 3
  // is just beside that.
  const std::vector<GroundTruthObstacle> scene = {
      truthRobotAt(1, 1.0, 0.0), truthRobotAt(2, 2.0, 0.1), truthRobotAt(3, 2.0, -0.16)};
  EXPECT_FALSE(hiddenBehindNearer(scene[0], scene));
  EXPECT_TRUE(hiddenBehindNearer(scene[1], scene));
  EXPECT_FALSE(hiddenBehindNearer(scene[2], scene));
  for (double factor : {1.0, 0.0, 0.3}) {
    PerceptOracleParameters p = exact();
    p.feature.hidden_rate_factor = factor;
    Oracle o(p);
    o.truth.obstacles = scene;
    std::array<int, 3> reported{};
    for (int cycle = 0; cycle < 4000; ++cycle) {
      FeatureObstaclePercept out;
      o.module.update(out);
      for (const auto& percept : out.obstacles)
        ++reported[percept.bearing_rad > 0.05 ? 1 : (percept.bearing_rad < -0.05 ? 2 : 0)];
    }
    EXPECT_EQ(reported[0], 4000);
    EXPECT_NEAR(reported[1] / 4000.0, factor, 0.02) << factor;
    EXPECT_EQ(reported[2], 4000);
  }
}

TEST(PerceptOracle, DistanceKnotsThatCannotWorkStopTheStartNamingTheKey) {
  const auto startError = [](const PerceptOracleParameters& p) -> std::string {
    PerceptOracle module;
    module.setParameters(p);
    try {
      module.start(ModuleContext{});
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  PerceptOracleParameters p;
  EXPECT_EQ(startError(p), "");
  p.feature.detection_rate_by_distance = {{0.5, 0.3}, {0.4, 0.8}};
  EXPECT_NE(startError(p).find("feature.detection_rate_by_distance[1]"), std::string::npos);
  p.feature.detection_rate_by_distance = {{0.5, 1.3}};
  EXPECT_NE(startError(p).find("rate in [0, 1]"), std::string::npos);
  p.feature.detection_rate_by_distance = {{0.5}};
  EXPECT_NE(startError(p).find("[distance_m, rate]"), std::string::npos);
  p.feature.detection_rate_by_distance.clear();
  p.color.hidden_rate_factor = 1.5;
  EXPECT_NE(startError(p).find("color.hidden_rate_factor"), std::string::npos);
  p.color.hidden_rate_factor = 1.0;
  p.sonar.detection_rate_by_distance = {{0.5, 0.5}};
  EXPECT_NE(startError(p).find("only the camera schemes"), std::string::npos);
  p.sonar.detection_rate_by_distance.clear();
  p.sonar.hidden_rate_factor = 0.5;  // the sonar's cones are not occluded in the oracle
  EXPECT_NE(startError(p).find("only the camera schemes"), std::string::npos);
}

TEST(PerceptOracle, SameSeedAndCycleGiveTheSamePercepts) {
  PerceptOracleParameters p;
  Oracle a(p);
  Oracle b(p);
  for (auto* o : {&a, &b}) {
    o->truth.obstacles = {truthRobotAt(1, 1.2, 0.05), truthRobotAt(2, 2.5, -0.2)};
  }
  FeatureObstaclePercept pa;
  FeatureObstaclePercept pb;
  a.module.update(pa);
  b.module.update(pb);
  ASSERT_EQ(pa.obstacles.size(), pb.obstacles.size());
  for (std::size_t i = 0; i < pa.obstacles.size(); ++i)
    EXPECT_EQ(pa.obstacles[i].distance_m, pb.obstacles[i].distance_m);
}

TEST(PerceptOracle, SonarSideAndSurfaceDistance) {
  Oracle o(exact());
  o.truth.obstacles = {truthRobotAt(1, 1.0, 0.6)};
  SonarObstaclePercept left;
  o.module.update(left);
  ASSERT_TRUE(left.valid);
  EXPECT_EQ(left.side, SonarObstaclePercept::Side::left);
  EXPECT_DOUBLE_EQ(left.distance_m, 0.85);
  EXPECT_FALSE(left.distance_is_upper_bound);
  // Nearer than the blind zone: the reading is the zone's edge, only an upper bound.
  o.truth.obstacles = {truthRobotAt(1, 0.32, 0.0)};
  SonarObstaclePercept touching;
  o.module.update(touching);
  ASSERT_TRUE(touching.valid);
  EXPECT_DOUBLE_EQ(touching.distance_m, PerceptOracleParameters{}.sonar_min_range_m);
  EXPECT_TRUE(touching.distance_is_upper_bound);
  o.truth.obstacles = {truthRobotAt(1, 1.0, 0.0)};
  SonarObstaclePercept both;
  o.module.update(both);
  EXPECT_EQ(both.side, SonarObstaclePercept::Side::both);
  o.truth.obstacles = {truthRobotAt(1, 2.0, 0.0)};
  SonarObstaclePercept none;
  o.module.update(none);
  EXPECT_FALSE(none.valid);
}

TEST(PerceptOracle, InvalidTruthGivesAnUnprocessedPercept) {
  Oracle o(exact());
  o.truth.valid = false;
  o.truth.obstacles = {truthRobotAt(1, 1.0, 0.0)};
  ColorObstaclePercept color;
  o.module.update(color);
  EXPECT_FALSE(color.image_processed);
  EXPECT_TRUE(color.obstacles.empty());
}

}  // namespace
}  // namespace cuefusion
