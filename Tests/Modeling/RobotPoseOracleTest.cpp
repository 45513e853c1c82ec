// RobotPoseOracle: truth passes through exactly at zero noise, noise has the configured
// spread, is seeded per robot and reproducible, invalid truth gives an invalid pose.
#include <gtest/gtest.h>

#include <cmath>

#include "Modules/Modeling/RobotPoseOracle/RobotPoseOracle.h"

namespace cuefusion {
namespace {

struct OracleHarness {
  RobotPoseOracle oracle;
  GroundTruth truth;
  RobotPose out;
  OracleHarness(double position_noise, double rotation_noise, int robot = 0, int seed = 1) {
    oracle.truth.bind(truth);
    oracle.setParameters({position_noise, rotation_noise, seed});
    ModuleContext context;
    context.robot_id = robot;
    oracle.start(context);
    truth.valid = true;
    truth.robot_pose = {{1.0, -2.0}, 0.5};
  }
  RobotPose run() {
    oracle.update(out);
    return out;
  }
};

TEST(RobotPoseOracle, ZeroNoiseIsExactTruth) {
  OracleHarness h(0.0, 0.0);
  const RobotPose p = h.run();
  EXPECT_TRUE(p.valid);
  EXPECT_EQ(p.pose.translation_m, Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(p.pose.rotation_rad, 0.5);
}

TEST(RobotPoseOracle, NoiseHasConfiguredSpread) {
  OracleHarness h(0.05, 0.02);
  double sx = 0, sxx = 0, sr = 0, srr = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const RobotPose p = h.run();
    const double ex = p.pose.translation_m.x() - 1.0, er = p.pose.rotation_rad - 0.5;
    sx += ex;
    sxx += ex * ex;
    sr += er;
    srr += er * er;
  }
  EXPECT_NEAR(sx / n, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sxx / n), 0.05, 0.002);
  EXPECT_NEAR(sr / n, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(srr / n), 0.02, 0.001);
  EXPECT_NEAR(h.out.deviation_m, 0.05 * std::sqrt(2.0), 1e-12);
}

TEST(RobotPoseOracle, SeededPerRobotAndReproducible) {
  OracleHarness a(0.05, 0.02, 0), b(0.05, 0.02, 0), c(0.05, 0.02, 1);
  for (int i = 0; i < 10; ++i) {
    const RobotPose pa = a.run(), pb = b.run(), pc = c.run();
    EXPECT_EQ(pa.pose.translation_m, pb.pose.translation_m);
    EXPECT_NE(pa.pose.translation_m, pc.pose.translation_m);
  }
}

TEST(RobotPoseOracle, InvalidTruthGivesInvalidPoseAndIsCounted) {
  OracleHarness h(0.0, 0.0);
  h.truth.valid = false;
  EXPECT_FALSE(h.run().valid);
  h.truth.valid = true;
  h.truth.robot_pose.rotation_rad = std::nan("");
  EXPECT_FALSE(h.run().valid);
  EXPECT_EQ(h.oracle.invalidTruthCycles(), 2);
}

}  // namespace
}  // namespace cuefusion
