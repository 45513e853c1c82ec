// ObstacleKalmanFilter predict and update against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include <numbers>

#include "Modules/Modeling/Tracking/ObstacleKalmanFilter.h"

namespace cuefusion {
namespace {

ObstacleProcessNoise noNoise() { return {0.0, 0.0, 0.0}; }

TEST(ObstacleKalmanFilter, PredictsWithRobotTranslationAndObstacleVelocity) {
  ObstacleKalmanFilter f({2.0, 1.0}, Eigen::Matrix2d::Identity() * 0.04, 0.1);
  f.updateVelocity({0.5, 0.0}, Eigen::Matrix2d::Identity() * 1e-12);  // v = (0.5, 0)
  Pose2D delta;
  delta.translation_m = {0.1, 0.0};  // robot walked 10 cm forward
  f.predict(delta, 0.2, noNoise());
  // p = (2 - 0.1 + 0.5 * 0.2, 1) = (2.0, 1.0)
  EXPECT_NEAR(f.position().x(), 2.0, 1e-9);
  EXPECT_NEAR(f.position().y(), 1.0, 1e-9);
  EXPECT_NEAR(f.velocity().x(), 0.5, 1e-6);
}

TEST(ObstacleKalmanFilter, PredictsIntoRotatedRobotFrame) {
  ObstacleKalmanFilter f({2.0, 1.0}, Eigen::Matrix2d::Identity(), 0.0);
  Pose2D delta;
  delta.rotation_rad = std::numbers::pi / 2.0;  // robot turned 90 degrees left
  f.predict(delta, 0.0, noNoise());
  EXPECT_NEAR(f.position().x(), 1.0, 1e-12);
  EXPECT_NEAR(f.position().y(), -2.0, 1e-12);
}

TEST(ObstacleKalmanFilter, PredictGrowsCovarianceByConstantVelocityModel) {
  // P0 = diag(1, 1, 4, 4), dt = 0.5, q = 1: P = F P F^T + Q with F = [I dt I; 0 I].
  ObstacleKalmanFilter f({0.0, 0.0}, Eigen::Matrix2d::Identity(), 2.0);
  f.predict(Pose2D{}, 0.5, {1.0, 0.0, 0.0});
  // position var = 1 + 0.25 * 4 + 0.125 / 3; cross = 0.5 * 4 + 0.125; velocity = 4 + 0.5
  EXPECT_NEAR(f.covariance()(0, 0), 1.0 + 1.0 + 0.125 / 3.0, 1e-12);
  EXPECT_NEAR(f.covariance()(0, 2), 2.0 + 0.125, 1e-12);
  EXPECT_NEAR(f.covariance()(2, 2), 4.5, 1e-12);
  EXPECT_NEAR(f.covariance()(0, 1), 0.0, 1e-12);
}

TEST(ObstacleKalmanFilter, UpdateWithEqualCovariancesMeetsHalfway) {
  ObstacleKalmanFilter f({1.0, 0.0}, Eigen::Matrix2d::Identity(), 0.0);
  f.updatePosition({2.0, 1.0}, Eigen::Matrix2d::Identity());
  EXPECT_NEAR(f.position().x(), 1.5, 1e-12);
  EXPECT_NEAR(f.position().y(), 0.5, 1e-12);
  EXPECT_NEAR(f.positionCovariance()(0, 0), 0.5, 1e-12);
  EXPECT_NEAR(f.positionCovariance()(1, 1), 0.5, 1e-12);
}

TEST(ObstacleKalmanFilter, UpdateWeightsByCovarianceAndMovesCorrelatedVelocity) {
  // P0 = I; z = (3, 0) with R = 1.75 I (only the x axis moves):
  // after predicting dt = 0.5: P_xx = 1.25, P_x,vx = 0.5, S = 3 -> x = 1.25, vx = 0.5.
  ObstacleKalmanFilter f({0.0, 0.0}, Eigen::Matrix2d::Identity(), 1.0);
  f.predict(Pose2D{}, 0.5, {0.0, 0.0, 0.0});  // P(0,0)=1.25, P(0,2)=0.5
  Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * 1.75;
  f.updatePosition({3.0, 0.0}, r);
  EXPECT_NEAR(f.position().x(), 3.0 * 1.25 / 3.0, 1e-12);
  EXPECT_NEAR(f.velocity().x(), 3.0 * 0.5 / 3.0, 1e-12);
  EXPECT_NEAR(f.positionCovariance()(0, 0), 1.25 - 1.25 * 1.25 / 3.0, 1e-12);
}

TEST(ObstacleKalmanFilter, MahalanobisDistance) {
  ObstacleKalmanFilter f({0.0, 0.0}, Eigen::Matrix2d::Identity(), 0.0);
  // S = 2 I; innovation (2, 0) -> 4 / 2 = 2.
  EXPECT_NEAR(f.mahalanobisSquared({2.0, 0.0}, Eigen::Matrix2d::Identity()), 2.0, 1e-12);
}

TEST(ObstacleKalmanFilter, RangeUpdateMovesAlongTheLineOfSightOnly) {
  // At (1, 0) with 0.1 m std per axis; a range of 0.9 with 0.1 m std: H = (1, 0, 0, 0),
  // S = 0.02, gain 0.5 -> x = 0.95, var(x) halves, y and its variance stay.
  ObstacleKalmanFilter f({1.0, 0.0}, Eigen::Matrix2d::Identity() * 0.01, 0.1);
  EXPECT_NEAR(f.rangeMahalanobisSquared(0.9, 0.01), 0.5, 1e-12);  // 0.01 / 0.02
  f.updateRange(0.9, 0.01);
  EXPECT_NEAR(f.position().x(), 0.95, 1e-12);
  EXPECT_NEAR(f.position().y(), 0.0, 1e-12);
  EXPECT_NEAR(f.positionCovariance()(0, 0), 0.005, 1e-12);
  EXPECT_NEAR(f.positionCovariance()(1, 1), 0.01, 1e-12);
}

TEST(ObstacleKalmanFilter, RangeUpdateOffAxisKeepsTheBearing) {
  ObstacleKalmanFilter f({0.6, 0.8}, Eigen::Matrix2d::Identity() * 0.01, 0.1);
  f.updateRange(0.8, 0.01);
  EXPECT_NEAR(f.position().norm(), 0.9, 1e-9);
  EXPECT_NEAR(std::atan2(f.position().y(), f.position().x()), std::atan2(0.8, 0.6), 1e-9);
}

}  // namespace
}  // namespace cuefusion
