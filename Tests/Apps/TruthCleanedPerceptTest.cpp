// cleanedByTruth: the reference percept of experiment h2 keeps the one detection of the true
// obstacle, and only when its distance is not grossly wrong.
#include <gtest/gtest.h>

#include "Apps/Common/TruthCleanedPercept.h"
#include "Tests/Support/ImageObstacles.h"
#include "Tests/Support/TruthObstacles.h"

namespace cuefusion::app {
namespace {

using test::imageObstacleAt;

GroundTruthObstacle truthAt(double distance_m, double bearing_rad) {
  return test::truthRobotAt(1, distance_m, bearing_rad);
}

FeatureObstaclePercept cleanedByTruthAt(const FeatureObstaclePercept& percept,
                                        const GroundTruthObstacle& truth, double max_error) {
  return cleanedByTruth(percept, &truth, max_error);
}

TEST(TruthCleanedPercept, KeepsOnlyTheDetectionNearestInBearingToTheTruth) {
  FeatureObstaclePercept percept;
  percept.obstacles = {imageObstacleAt(2.0, 0.40), imageObstacleAt(3.1, 0.91),
                       imageObstacleAt(1.2, 0.60)};
  percept.features = 40;
  percept.obstacle_matches = 7;
  percept.image_processed = true;
  const FeatureObstaclePercept cleaned = cleanedByTruthAt(percept, truthAt(3.0, 0.90), 0.4);
  ASSERT_EQ(cleaned.obstacles.size(), 1U);
  EXPECT_DOUBLE_EQ(cleaned.obstacles[0].distance_m, 3.1);
  EXPECT_EQ(cleaned.features, 40);
  EXPECT_EQ(cleaned.obstacle_matches, 7);
  EXPECT_TRUE(cleaned.image_processed);
}

TEST(TruthCleanedPercept, DropsTheTrueObstaclesDetectionWhenItsDistanceIsGross) {
  FeatureObstaclePercept percept;
  percept.obstacles = {imageObstacleAt(1.7, 0.90)};  // 43 % short of 3.0 m
  EXPECT_TRUE(cleanedByTruthAt(percept, truthAt(3.0, 0.90), 0.4).obstacles.empty());
  EXPECT_EQ(cleanedByTruthAt(percept, truthAt(3.0, 0.90), 0.5).obstacles.size(), 1U);
}

TEST(TruthCleanedPercept, NearestInBearingAcrossPi) {
  FeatureObstaclePercept percept;
  percept.obstacles = {imageObstacleAt(2.0, -3.10), imageObstacleAt(2.0, 2.80)};
  const FeatureObstaclePercept cleaned = cleanedByTruthAt(percept, truthAt(2.0, 3.12), 0.4);
  ASSERT_EQ(cleaned.obstacles.size(), 1U);
  EXPECT_DOUBLE_EQ(cleaned.obstacles[0].bearing_rad, -3.10);
}

TEST(TruthCleanedPercept, NoDetectionsStayNone) {
  EXPECT_TRUE(cleanedByTruthAt({}, truthAt(2.0, 0.0), 0.4).obstacles.empty());
}

TEST(TruthCleanedPercept, WithoutATruthNoDetectionIsKeptButTheFrameIsStillCounted) {
  FeatureObstaclePercept percept;
  percept.obstacles = {imageObstacleAt(2.0, 0.4)};
  percept.features = 12;
  percept.image_processed = true;
  const FeatureObstaclePercept cleaned = cleanedByTruth(percept, nullptr, 0.4);
  EXPECT_TRUE(cleaned.obstacles.empty());
  EXPECT_EQ(cleaned.features, 12);
  EXPECT_TRUE(cleaned.image_processed);
}

}  // namespace
}  // namespace cuefusion::app
