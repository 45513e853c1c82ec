// A robot's cognition in another process (`cuefusion robot`), fed over LCM UDP multicast on
// this host only (ttl=0), answers every cycle with the output of its real modules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "Messages/Converters.h"
#include "Messages/LcmRobotLink.h"
#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Infrastructure/OdometryData.h"
#include "Representations/Infrastructure/SonarData.h"
#include "Tests/Support/RobotProcess.h"

namespace cuefusion {
namespace {

/// Sensor inputs of one cycle: no camera frame, both sonars clear, no odometry motion.
cuefusion_msgs::FrameInputs clearPathInputs(int cycle) {
  Blackboard sensors;
  sensors.get<FrameInfo>() = {cycle, cycle / 30.0, 1.0 / 30.0};
  sensors.get<CameraInfo>() = CameraInfo{};
  sensors.get<CameraImage>() = CameraImage{};
  sensors.get<JointAngles>() = {0.0, 0.35};
  sensors.get<SonarData>() = {std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::infinity(), true};
  sensors.get<OdometryData>() = OdometryData{};
  return makeFrameInputs(0, sensors);
}

TEST(RobotProcess, AnswersEachCycleOverUdpMulticastWithItsRealModules) {
  const std::string url = test::privateLcmUrl(0);
  test::RobotProcess robot("--scenario crossing --robot 0 --lcm '" + url + "' --idle-timeout 2");
  ASSERT_TRUE(robot.started()) << robot.command();

  lcm::LCM lcm(url);
  ASSERT_TRUE(lcm.good()) << url;
  LcmRobotClient client(lcm, 0);
  // The robot process needs a moment to load its models: resend cycle 0 until it answers.
  std::optional<cuefusion_msgs::WalkCommand> answer;
  for (int attempt = 0; attempt < 60 && !answer; ++attempt) {
    answer = client.exchange(clearPathInputs(0), 500);
  }
  ASSERT_TRUE(answer.has_value()) << "no answer from " << robot.command();
  constexpr int kCycles = 30;
  double max_head_yaw_rad = 0.0;
  for (int cycle = 1; cycle < kCycles; ++cycle) {
    answer = client.exchange(clearPathInputs(cycle), 5000);
    ASSERT_TRUE(answer.has_value()) << "cycle " << cycle;
    EXPECT_EQ(answer->robot_id, 0);
    EXPECT_EQ(answer->cycle, cycle);
    EXPECT_TRUE(std::isfinite(answer->vx_mps) && std::isfinite(answer->vy_mps) &&
                std::isfinite(answer->omega_radps));
    max_head_yaw_rad = std::max(max_head_yaw_rad, std::abs(answer->head_yaw_rad));
  }
  // Its modules ran: without a global pose (no self-locator, and this sensor side sends no
  // SimTruth for the pose oracle) the behaviour keeps the robot standing, while the head scan
  // turns.
  EXPECT_EQ(answer->vx_mps, 0.0);
  EXPECT_EQ(answer->omega_radps, 0.0);
  EXPECT_GT(max_head_yaw_rad, 0.2);

  const auto [status, report, output] = robot.finish();
  EXPECT_EQ(status, 0) << output;
  ASSERT_FALSE(report.is_discarded()) << output;
  EXPECT_GE(report.at("cycles").get<int>(), kCycles);
  EXPECT_EQ(report.at("bad_inputs").get<int>(), 0);
}

}  // namespace
}  // namespace cuefusion
