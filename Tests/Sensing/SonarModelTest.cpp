// SonarModel: range gating, side and bearing, rejected readings counted.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "Framework/Error.h"
#include "Modules/Sensing/SonarModel/SonarModel.h"

namespace cuefusion {
namespace {

struct SonarFixture : ::testing::Test {
  SonarData data;
  RobotPose pose;             // invalid: no structure is known to be near
  KnownFieldStructure field;  // the SPL field
  SonarModel model;
  SonarObstaclePercept run(double left_m, double right_m) {
    data.left_distance_m = left_m;
    data.right_distance_m = right_m;
    data.updated = true;
    model.sonar.bind(data);
    model.pose.bind(pose);
    model.field.bind(field);
    SonarObstaclePercept out;
    model.update(out);
    return out;
  }
};

TEST_F(SonarFixture, LeftOnly) {
  const auto p = run(0.8, 2.5);
  ASSERT_TRUE(p.valid);
  EXPECT_EQ(p.side, SonarObstaclePercept::Side::left);
  EXPECT_DOUBLE_EQ(p.distance_m, 0.8);
  EXPECT_GT(p.bearing_rad, 0.0);
}

TEST_F(SonarFixture, ThePerceptCarriesTheConesGeometry) {
  SonarModelParameters p = model.parameters();
  p.cone_half_width_rad = 0.4;
  p.left_axis_rad = 0.5;
  model.setParameters(p);
  const auto out = run(0.8, 2.5);
  EXPECT_DOUBLE_EQ(out.cone_half_width_rad, 0.4);
  EXPECT_DOUBLE_EQ(out.left_axis_rad, 0.5);
  EXPECT_DOUBLE_EQ(out.right_axis_rad, -0.4363);
}

TEST_F(SonarFixture, RightNearerThanLeft) {
  const auto p = run(1.2, 0.6);
  EXPECT_EQ(p.side, SonarObstaclePercept::Side::right);
  EXPECT_DOUBLE_EQ(p.distance_m, 0.6);
  EXPECT_LT(p.bearing_rad, 0.0);
}

TEST_F(SonarFixture, BothWhenReadingsAgree) {
  const auto p = run(0.70, 0.75);
  EXPECT_EQ(p.side, SonarObstaclePercept::Side::both);
  EXPECT_DOUBLE_EQ(p.distance_m, 0.70);
  EXPECT_NEAR(p.bearing_rad, 0.0, 1e-12);
}

TEST_F(SonarFixture, AReadingAtTheBlindZoneEdgeIsOnlyAnUpperBound) {
  // A sonar reads every echo nearer than its minimum range as the minimum (0.2 m).
  auto p = run(0.2, 2.5);
  ASSERT_TRUE(p.valid);
  EXPECT_EQ(p.side, SonarObstaclePercept::Side::left);
  EXPECT_DOUBLE_EQ(p.distance_m, 0.2);
  EXPECT_TRUE(p.distance_is_upper_bound);
  p = run(0.21, 2.5);
  EXPECT_FALSE(p.distance_is_upper_bound);
  // Both cones: the nearer reading decides.
  p = run(0.3, 0.2);
  EXPECT_EQ(p.side, SonarObstaclePercept::Side::both);
  EXPECT_TRUE(p.distance_is_upper_bound);
  p = run(0.3, 0.35);
  EXPECT_FALSE(p.distance_is_upper_bound);
}

TEST_F(SonarFixture, BeyondRangeIsNoObstacleAndNotAnError) {
  const auto p = run(1.6, 2.55);
  EXPECT_FALSE(p.valid);
  EXPECT_EQ(p.rejected_readings, 0);
}

TEST_F(SonarFixture, NaNAndTooNearAreRejectedAndCounted) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto p = run(nan, 0.1);
  EXPECT_FALSE(p.valid);
  EXPECT_EQ(p.rejected_readings, 2);
  p = run(nan, 1.0);
  EXPECT_TRUE(p.valid);
  EXPECT_EQ(p.side, SonarObstaclePercept::Side::right);
  EXPECT_EQ(p.rejected_readings, 1);
  EXPECT_EQ(model.rejectedTotal(), 3);
  p = run(std::numeric_limits<double>::infinity(), -1.0);
  EXPECT_FALSE(p.valid);
  EXPECT_EQ(model.rejectedTotal(), 5);
}

TEST_F(SonarFixture, FreeRangeIsUpToTheEchoOrTheTrustedRangeAndNothingAfterADropout) {
  auto p = run(0.8, 5.0);  // left echo at 0.8 m; right: nothing echoed
  EXPECT_DOUBLE_EQ(p.left_free_m, 0.8);
  EXPECT_DOUBLE_EQ(p.right_free_m, 1.5);  // beyond 1.5 m the sonar is not trusted
  p = run(std::numeric_limits<double>::quiet_NaN(), 0.1);
  EXPECT_DOUBLE_EQ(p.left_free_m, 0.0);   // dropout: nothing known
  EXPECT_DOUBLE_EQ(p.right_free_m, 0.0);  // ringing: nothing known
  EXPECT_DOUBLE_EQ(p.left_axis_rad, 0.4363);
  EXPECT_DOUBLE_EQ(p.right_axis_rad, -0.4363);
}

TEST_F(SonarFixture, NoNewMeasurementGivesNoObstacle) {
  data.left_distance_m = 0.5;
  data.updated = false;
  model.sonar.bind(data);
  model.pose.bind(pose);
  model.field.bind(field);
  SonarObstaclePercept out;
  model.update(out);
  EXPECT_FALSE(out.valid);
}

/// The robot 0.5 m from the +y barrier (y = 3.7), its left sensor's axis square to it.
/// The barrier along that sensor's axis: 0.5 m from the centre, less the mount's 0.05 m.
const double kBarrierFromLeftSensorM = 0.5 - 0.05 * std::cos(0.4363);

void faceTheBarrierWithTheLeftSensor(RobotPose& pose) {
  pose.valid = true;
  pose.deviation_m = 0.0;
  pose.pose = {{0.0, 3.2}, M_PI / 2 - 0.4363};
}

TEST_F(SonarFixture, AnEchoOfTheKnownBarrierIsNoObstacleButTheConeStaysFreeUpToIt) {
  faceTheBarrierWithTheLeftSensor(pose);
  const double wall_m = kBarrierFromLeftSensorM;
  auto p = run(wall_m + 0.01, 5.0);
  EXPECT_FALSE(p.valid);
  EXPECT_EQ(p.structure_echoes, 1);
  EXPECT_EQ(p.rejected_readings, 0);  // not a bad reading
  EXPECT_NEAR(p.left_free_m, wall_m + 0.01, 1e-12);
  // A robot in front of the barrier echoes nearer than the barrier: an obstacle.
  p = run(wall_m - 0.2, 5.0);
  ASSERT_TRUE(p.valid);
  EXPECT_EQ(p.side, SonarObstaclePercept::Side::left);
  EXPECT_EQ(p.structure_echoes, 0);
  // Both cones: the right cone reaches the barrier only at its edge (about 0.5 m away); its
  // echo of a robot 0.3 m away stays while the left cone's barrier echo goes.
  p = run(wall_m, 0.3);
  ASSERT_TRUE(p.valid);
  EXPECT_EQ(p.side, SonarObstaclePercept::Side::right);
  EXPECT_DOUBLE_EQ(p.distance_m, 0.3);
  EXPECT_EQ(p.structure_echoes, 1);
  EXPECT_EQ(model.structureEchoesTotal(), 2);
}

TEST_F(SonarFixture, TheStructureIsTheKnownFieldStructureItIsGiven) {
  // The same echo in a field whose barrier is 0.3 m further out (or has none) is an obstacle.
  faceTheBarrierWithTheLeftSensor(pose);
  const double echo_m = kBarrierFromLeftSensorM + 0.01;
  EXPECT_FALSE(run(echo_m, 5.0).valid);
  field.barrier_half_y_m = 4.0;
  EXPECT_TRUE(run(echo_m, 5.0).valid);
  field.barrier_half_y_m = 0.0;
  EXPECT_TRUE(run(echo_m, 5.0).valid);
  // The barrier moved in to where the echo is: the echo is the structure again.
  field.barrier_half_y_m = 3.7 - 0.2;
  EXPECT_FALSE(run(echo_m - 0.2, 5.0).valid);
}

TEST_F(SonarFixture, ThePoseUncertaintyWidensTheStructuresTolerance) {
  faceTheBarrierWithTheLeftSensor(pose);
  const double wall_m = kBarrierFromLeftSensorM;
  EXPECT_TRUE(run(wall_m - 0.15, 5.0).valid);  // beyond the 0.1 m tolerance
  pose.deviation_m = 0.05;                     // + 2 x 0.05 m
  EXPECT_FALSE(run(wall_m - 0.15, 5.0).valid);
}

TEST_F(SonarFixture, WithoutAPoseOrWithTheFilterOffEveryEchoCounts) {
  faceTheBarrierWithTheLeftSensor(pose);
  pose.valid = false;
  auto p = run(0.47, 5.0);
  EXPECT_TRUE(p.valid);
  EXPECT_EQ(p.structure_echoes, 0);
  pose.valid = true;
  pose.pose.translation_m.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(run(0.47, 5.0).valid);
  faceTheBarrierWithTheLeftSensor(pose);
  SonarModelParameters off;
  off.structure_echoes.enabled = false;
  model.setParameters(off);
  EXPECT_TRUE(run(0.47, 5.0).valid);
}

TEST_F(SonarFixture, BadStructureParametersAreNamedAtStart) {
  const ModuleContext context;
  EXPECT_NO_THROW(model.start(context));
  const auto expect_named = [&](SonarModelParameters bad, const std::string& key) {
    model.setParameters(bad);
    try {
      model.start(context);
      ADD_FAILURE() << key << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("structure_echoes." + key), std::string::npos)
          << e.what();
    }
  };
  SonarModelParameters bad;
  bad.structure_echoes.rays_per_cone = 0;
  expect_named(bad, "rays_per_cone");
  bad = {};
  bad.structure_echoes.tolerance_m = -0.1;
  expect_named(bad, "tolerance_m");
  bad = {};
  bad.cone_half_width_rad = 2.0;
  model.setParameters(bad);
  try {
    model.start(context);
    ADD_FAILURE() << "cone_half_width_rad 2 accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("SonarModel cone_half_width_rad: 2"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace cuefusion
