// SonarModel against Sim2D's sonar: the echoes of the barrier, posts and nets that the robot's
// field configuration predicts are recognised under the simulated noise, and a robot standing
// in front of the structure still is an obstacle.
#include <gtest/gtest.h>

#include <cmath>

#include "Modules/Sensing/SonarModel/SonarModel.h"
#include "SimTestScenes.h"

namespace cuefusion::sim2d {
namespace {

using test::quietScene;
using test::robotAt;

struct Count {
  int readings = 0;  ///< cycles with an echo within the trusted range
  int obstacles = 0;
};

/// Robot 0 at `pose` (and optionally robot 1 at `other`), 200 noisy sonar cycles through
/// SonarModel with the true pose.
Count run(const Pose2D& pose, const Pose2D* other = nullptr) {
  ScenarioSettings s = quietScene();
  s.sonar.noise_sigma_m = SonarSettings{}.noise_sigma_m;
  s.robots = {robotAt(0, pose.translation_m.x(), pose.translation_m.y(), pose.rotation_rad)};
  if (other)
    s.robots.push_back(
        robotAt(1, other->translation_m.x(), other->translation_m.y(), other->rotation_rad));
  Simulator sim(s, test::noCognition());
  SonarModel model;
  RobotPose robot_pose;
  robot_pose.pose = pose;
  robot_pose.valid = true;
  SonarData data;
  const KnownFieldStructure field;  // Sim2D's default field is the SPL field
  model.sonar.bind(data);
  model.pose.bind(robot_pose);
  model.field.bind(field);
  Count count;
  for (int cycle = 0; cycle < 200; ++cycle) {
    data = sim.measureSonar(0);
    SonarObstaclePercept out;
    model.update(out);
    if (std::min(data.left_distance_m, data.right_distance_m) <= 1.5) ++count.readings;
    if (out.valid) ++count.obstacles;
  }
  return count;
}

TEST(SonarStructureEcho, TheBarrierPostsAndNetsAreRecognisedUnderTheSonarsNoise) {
  const Pose2D poses[] = {
      {{0.0, 3.3}, M_PI / 2},        // facing the +y barrier 0.4 m away
      {{1.0, 2.6}, M_PI / 2 + 0.5},  // 1.1 m from it, obliquely
      {{2.0, -3.2}, 0.2},            // walking along the -y barrier, 0.5 m beside it
      {{-4.3, 2.0}, M_PI - 0.3},     // into the corner towards the -x barrier
      {{4.1, 0.1}, 0.0},             // into the +x goal: the net's back and sides
      {{-4.75, 0.3}, M_PI / 2},      // inside the -x goal, facing its side net
      {{3.9, 0.75}, 0.0},            // facing the +x goal's left post from 0.6 m
  };
  for (const auto& pose : poses) {
    const Count count = run(pose);
    EXPECT_EQ(count.readings, 200) << pose.translation_m.transpose();
    EXPECT_EQ(count.obstacles, 0) << pose.translation_m.transpose();
  }
}

TEST(SonarStructureEcho, ARobotInFrontOfTheStructureStaysAnObstacle) {
  // 0.45 m in front of the barrier, and 0.5 m in front of the net's back.
  const Pose2D at_wall{{0.0, 2.6}, M_PI / 2};
  const Pose2D robot_before_wall{{0.0, 3.05}, -M_PI / 2};
  EXPECT_EQ(run(at_wall, &robot_before_wall).obstacles, 200);
  const Pose2D into_goal{{3.7, 0.0}, 0.0};
  const Pose2D robot_in_goal{{4.3, 0.0}, M_PI};
  EXPECT_EQ(run(into_goal, &robot_in_goal).obstacles, 200);
}

}  // namespace
}  // namespace cuefusion::sim2d
