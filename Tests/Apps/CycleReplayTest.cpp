// Cycle logs of simulated runs: `sim --log` then `replay` reproduces every motion output; the
// logged truth is what the oracle modules need; another configuration is named, not hidden.
#include <gtest/gtest.h>

#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <cuefusion_msgs/BehaviorActivation.hpp>
#include "Apps/Common/CycleLogObserver.h"
#include "Apps/Common/CycleReplay.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Tests/Support/RunCuefusion.h"

namespace cuefusion::app {
namespace {

const std::filesystem::path kConfigRoot = std::filesystem::path(CUEFUSION_SOURCE_DIR) / "Config";

/// Logs `seconds` of the scenario (whole pipeline on rendered images for `crossing`).
std::string logRun(const std::string& scenario, double seconds, const std::string& name) {
  const auto location = sim2d::resolveScenario(kConfigRoot, scenario);
  sim2d::SimulatorOptions options;
  options.config_root = kConfigRoot;
  options.config_scenario = location.config_scenario;
  options.duration_s = seconds;
  sim2d::Simulator sim(sim2d::loadScenarioFile(location.file), options);
  std::string path = ::testing::TempDir() + name;
  CycleLogObserver log(path);
  sim.observeCognitions(&log);
  sim.run();
  EXPECT_EQ(log.cycles(), sim.cycle());  // crossing: robot 0 alone runs a cognition
  return path;
}

/// Copies a log, passing each event through `edit`, which may change it or drop it (false).
template <class Edit>
std::string copyLog(const std::string& path, const std::string& name, Edit edit) {
  std::string copy_path = ::testing::TempDir() + name;
  lcm::LogFile in(path, "r");
  lcm::LogFile out(copy_path, "w");
  while (const lcm::LogEvent* event = in.readNextEvent()) {
    lcm::LogEvent copy = *event;  // writeEvent takes a mutable event
    std::vector<char> bytes(static_cast<const char*>(event->data),
                            static_cast<const char*>(event->data) + event->datalen);
    if (!edit(copy.channel, bytes)) continue;
    copy.data = bytes.data();
    copy.datalen = static_cast<int32_t>(bytes.size());
    out.writeEvent(&copy);
  }
  return copy_path;
}

TEST(CycleReplay, ARenderedRunReplaysToTheSameOutputsEveryCycle) {
  const std::string path = logRun("crossing", 1.0, "replay_same.lcmlog");
  const ReplayResult r = replayCycleLog(path, {kConfigRoot, "crossing", ""}, 0);
  EXPECT_EQ(r.cycles, 30);
  EXPECT_EQ(r.compared, 30);
  EXPECT_EQ(r.mismatches, 0);
  EXPECT_EQ(r.activations_compared, 30);  // BehaviorControl's record, every cycle
  EXPECT_EQ(r.activation_mismatches, 0);
  EXPECT_TRUE(r.identical());
  EXPECT_EQ(r.bad_inputs, 0);  // every PNG image decoded to its size
  EXPECT_EQ(r.trailing_bytes, 0);
  EXPECT_TRUE(r.modules_with_other_parameters.empty());
  std::filesystem::remove(path);
}

TEST(CycleReplay, WithoutTheLoggedTruthThePoseOracleCannotReplay) {
  const std::string path = logRun("crossing", 1.0, "replay_truth.lcmlog");
  const std::string stripped = copyLog(
      path, "replay_no_truth.lcmlog", [](const std::string& channel, std::vector<char>& /*bytes*/) {
        return channel.rfind("CUEFUSION_TRUTH_", 0) != 0;
      });
  const ReplayResult r = replayCycleLog(stripped, {kConfigRoot, "crossing", ""}, 0);
  EXPECT_EQ(r.cycles, 30);
  EXPECT_GT(r.mismatches, 0);  // RobotPoseOracle has no pose, so the walker does otherwise
  std::filesystem::remove(path);
  std::filesystem::remove(stripped);
}

TEST(CycleReplay, ABehaviourThatDidOtherwiseIsNotIdentical) {
  const std::string path = logRun("crossing", 0.5, "replay_behaviour.lcmlog");
  int edited = 0;
  const std::string edited_path =
      copyLog(path, "replay_behaviour_edited.lcmlog",
              [&](const std::string& channel, std::vector<char>& bytes) {
                if (channel != "CUEFUSION_BEHAVIOR_0" || edited > 0) return true;
                cuefusion_msgs::BehaviorActivation m{};
                EXPECT_EQ(m.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
                          static_cast<int>(bytes.size()));
                if (m.options.empty()) return true;
                m.options.back().state += "_elsewhere";
                bytes.resize(static_cast<std::size_t>(m.getEncodedSize()));
                m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
                ++edited;
                return true;
              });
  ASSERT_EQ(edited, 1);
  const ReplayResult r = replayCycleLog(edited_path, {kConfigRoot, "crossing", ""}, 0);
  EXPECT_EQ(r.mismatches, 0);  // the motion is the same
  EXPECT_EQ(r.activation_mismatches, 1);
  EXPECT_FALSE(r.identical());
  std::filesystem::remove(path);
  std::filesystem::remove(edited_path);
}

TEST(CycleReplay, AnotherConfigurationNamesTheModulesWhoseParametersDiffer) {
  const std::string path = logRun("crossing", 0.2, "replay_other.lcmlog");
  const ReplayResult r = replayCycleLog(path, {kConfigRoot, "", ""}, 0);
  EXPECT_FALSE(r.modules_with_other_parameters.empty());
  const ReplayResult none = replayCycleLog(path, {kConfigRoot, "crossing", ""}, 7);
  EXPECT_EQ(none.cycles, 0);  // robot 7 is not in the log
  EXPECT_FALSE(none.identical());
  std::filesystem::remove(path);
}

TEST(CycleReplay, SimLogThenReplayFromTheCommandLine) {
  const std::string config = " --config " + kConfigRoot.string();
  const std::string log = ::testing::TempDir() + "replay_cli.lcmlog";
  const auto [sim_status, sim_text] =
      test::runCuefusion("sim" + config + " --scenario crossing --duration 0.5 --quiet --out " +
                         ::testing::TempDir() + "replay_cli_out --log " + log);
  ASSERT_EQ(sim_status, 0) << sim_text;
  const auto [status, text] =
      test::runCuefusion("replay " + log + config + " --scenario crossing --json");
  EXPECT_EQ(status, 0) << text;
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["cycles"], 15);
  EXPECT_EQ(j["compared"], 15);
  EXPECT_EQ(j["mismatches"], 0);
  EXPECT_EQ(j["activations_compared"], 15);
  EXPECT_TRUE(j["identical"].get<bool>());
  std::filesystem::remove(log);
}

}  // namespace
}  // namespace cuefusion::app
