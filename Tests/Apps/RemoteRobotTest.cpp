// A robot's cognition in its own process (`cuefusion robot`), driven by Sim2D over LCM, walks
// exactly as the same cognition in the simulator's process: everything it needs crosses the
// boundary (raw images, sonar, odometry, and Sim2D's truth for the pose oracle).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "Apps/Common/LcmRemoteCognition.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"
#include "Tests/Support/RobotProcess.h"
#include "Tests/Support/RunCuefusion.h"

namespace cuefusion::app {
namespace {

const std::filesystem::path kConfigRoot = std::filesystem::path(CUEFUSION_SOURCE_DIR) / "Config";

/// Robot 0's trajectory over `seconds` of `crossing`, its cognition local or behind `remote`;
/// `at_end` runs while the simulator (and what `remote` made) still exists.
std::vector<sim2d::TrajectorySample> crossing(
    double seconds, bool camera,
    const std::function<std::unique_ptr<sim2d::RemoteCognition>(int)>& remote,
    const std::function<void()>& at_end = {}) {
  const auto location = sim2d::resolveScenario(kConfigRoot, "crossing");
  sim2d::SimulatorOptions options;
  options.config_root = kConfigRoot;
  options.config_scenario = location.config_scenario;
  options.duration_s = seconds;
  options.remote_cognition = remote;
  options.camera = camera;
  sim2d::Simulator sim(sim2d::loadScenarioFile(location.file), options);
  sim.run();
  if (at_end) at_end();
  return sim.records().front().trajectory;
}

/// Runs `crossing` with robot 0's cognition in a `cuefusion robot` process and in this one, and
/// checks that both walk the same, pose for pose.
void expectTheSameWalkRemoteAndLocal(bool camera, int salt) {
  const std::string url = test::privateLcmUrl(salt);
  test::RobotProcess robot("--config " + kConfigRoot.string() +
                           " --scenario crossing --robot 0 --lcm '" + url + "' --idle-timeout 3");
  ASSERT_TRUE(robot.started()) << robot.command();
  constexpr double kSeconds = 1.5;
  std::vector<sim2d::TrajectorySample> remote_run;
  long missed = -1;
  {
    lcm::LCM lcm(url);
    ASSERT_TRUE(lcm.good()) << url;
    LcmRemoteCognition* link = nullptr;
    remote_run = crossing(
        kSeconds, camera,
        [&](int id) -> std::unique_ptr<sim2d::RemoteCognition> {
          if (id != 0) return nullptr;
          auto made = std::make_unique<LcmRemoteCognition>(lcm, id);
          link = made.get();
          return made;
        },
        [&] { missed = link != nullptr ? link->missedCycles() : -1; });
    ASSERT_NE(link, nullptr);
  }
  const auto local_run = crossing(kSeconds, camera, {});
  EXPECT_EQ(missed, 0);
  ASSERT_EQ(remote_run.size(), local_run.size());
  for (std::size_t i = 0; i < local_run.size(); ++i) {
    EXPECT_EQ(remote_run[i].pose.translation_m, local_run[i].pose.translation_m) << "sample " << i;
    EXPECT_EQ(remote_run[i].pose.rotation_rad, local_run[i].pose.rotation_rad) << "sample " << i;
  }
  // It walked (the pose oracle had its truth): a standing robot would match trivially.
  EXPECT_GT((local_run.back().pose.translation_m - local_run.front().pose.translation_m).norm(),
            0.05);

  const auto [status, report, output] = robot.finish();
  EXPECT_EQ(status, 0) << output;
  ASSERT_FALSE(report.is_discarded()) << output;
  EXPECT_EQ(report.at("cycles").get<int>(), 45);
  EXPECT_EQ(report.at("cycles_with_truth").get<int>(), 45);
}

TEST(RemoteRobot, WalksAsTheSameCognitionInTheSimulatorsProcess) {
  expectTheSameWalkRemoteAndLocal(false, 7919);  // sonar, odometry and truth; small messages
}

TEST(RemoteRobot, WithRenderedImagesWalksAsTheSameCognitionInTheSimulatorsProcess) {
  const auto limit = udpReceiveBufferLimitBytes();
  if (!limit || *limit < kImageReceiveBufferBytes)
    GTEST_SKIP() << "net.core.rmem_max " << (limit ? *limit : -1)
                 << " bytes: 0.9 MB image messages cannot arrive over udpm on this host";
  expectTheSameWalkRemoteAndLocal(true, 104729);
}

TEST(RemoteRobot, SimRemoteRobotFromTheCommandLineWalksAsSimDoes) {
  const std::string url = test::privateLcmUrl(31337);
  const std::string robot_log = ::testing::TempDir() + "remote_robot.lcmlog";
  test::RobotProcess robot("--config " + kConfigRoot.string() +
                           " --scenario crossing --robot 0 --lcm '" + url +
                           "' --idle-timeout 3 --log " + robot_log);
  ASSERT_TRUE(robot.started()) << robot.command();
  const std::string sim = "sim --config " + kConfigRoot.string() +
                          " --scenario crossing --duration 1 --no-camera --quiet --json --out " +
                          ::testing::TempDir() + "remote_cli";
  const auto [remote_status, remote_text] =
      test::runCuefusion(sim + " --remote-robot 0 --lcm '" + url + "'");
  ASSERT_EQ(remote_status, 0) << remote_text;
  const auto [local_status, local_text] = test::runCuefusion(sim);
  ASSERT_EQ(local_status, 0) << local_text;
  const nlohmann::json remote = nlohmann::json::parse(remote_text);
  const nlohmann::json local = nlohmann::json::parse(local_text);
  EXPECT_EQ(remote["remote_robot"]["missed_cycles"], 0);
  EXPECT_EQ(remote["robots"][0]["path_length_m"], local["robots"][0]["path_length_m"]);
  EXPECT_GT(local["robots"][0]["path_length_m"].get<double>(), 0.05);
  const auto [status, report, output] = robot.finish();
  EXPECT_EQ(status, 0) << output;
  ASSERT_FALSE(report.is_discarded()) << output;
  EXPECT_EQ(report.at("cycles_with_truth").get<int>(), 30);
  // What the robot process logged replays to what it answered.
  const auto [replay_status, replay_text] = test::runCuefusion(
      "replay " + robot_log + " --config " + kConfigRoot.string() + " --scenario crossing --json");
  EXPECT_EQ(replay_status, 0) << replay_text;
  const nlohmann::json replayed = nlohmann::json::parse(replay_text);
  EXPECT_EQ(replayed["cycles"], 30);
  EXPECT_EQ(replayed["compared"], 30);
  EXPECT_EQ(replayed["mismatches"], 0);
  std::filesystem::remove(robot_log);
}

TEST(RemoteRobot, ARobotWithoutACognitionCannotBeRemote) {
  const auto [status, text] =
      test::runCuefusion("sim --config " + kConfigRoot.string() +
                         " --scenario crossing --duration 0.1 --quiet --out " +
                         ::testing::TempDir() + "remote_none --remote-robot 3 2>&1");
  EXPECT_EQ(status, 2);
  EXPECT_NE(text.find("--remote-robot 3 is no robot with a cognition"), std::string::npos) << text;
}

}  // namespace
}  // namespace cuefusion::app
