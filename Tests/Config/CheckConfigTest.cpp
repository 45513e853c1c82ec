// check-config over the committed configuration, and its errors on broken scenarios.
#include <gtest/gtest.h>

#include <tuple>

#include "Apps/Common/ConfigCheck.h"
#include "Framework/ConfigPaths.h"
#include "Framework/Module.h"
#include "Framework/ModuleRegistry.h"
#include "Tests/Support/RunCuefusion.h"
#include "Tests/Support/TempConfig.h"

namespace cuefusion {

/// Two toy representations and modules that depend on each other in a cycle.
struct CheckCycleX {
  int value = 0;
};
CUEFUSION_REPRESENTATION(CheckCycleX);
struct CheckCycleY {
  int value = 0;
};
CUEFUSION_REPRESENTATION(CheckCycleY);
class CheckCycleMakerX : public Module<> {
 public:
  Requires<CheckCycleY> y{this};
  Provides<CheckCycleX> x{this};
  void update(CheckCycleX& out) { out.value = y->value; }
};
class CheckCycleMakerY : public Module<> {
 public:
  Requires<CheckCycleX> x{this};
  Provides<CheckCycleY> y{this};
  void update(CheckCycleY& out) { out.value = x->value; }
};
CUEFUSION_MODULE(CheckCycleMakerX, "Test")
CUEFUSION_MODULE(CheckCycleMakerY, "Test")

namespace {

using test::TempConfig;

/// Runs the cuefusion executable; returns exit status and stdout+stderr.
std::pair<int, std::string> runCli(const std::string& arguments) {
  return test::runCuefusion(arguments + " 2>&1");
}

TEST(CheckConfig, EveryCommittedScenarioIsValid) {
  const auto root = std::filesystem::path(CUEFUSION_SOURCE_DIR) / "Config";
  const auto scenarios = app::listScenarios(root);
  ASSERT_FALSE(scenarios.empty());
  for (const auto& name : scenarios) {
    const auto check = app::checkScenario(root, name);
    EXPECT_TRUE(check.ok) << name << ": " << check.error;
    EXPECT_FALSE(check.order.empty()) << name;
    // No committed override silently swaps a Default value for the code's.
    EXPECT_TRUE(check.warnings.empty()) << name << ": " << check.warnings.front();
  }
}

/// As Config/Default/modules.yaml: the sonar only (SonarModel's RobotPose input is off).
constexpr const char* kDefaultModules = "boundary: [SonarData]\nproviders:\n  RobotPose: off\n";

TEST(CheckConfig, CommittedConfigPassesOnTheCommandLine) {
  const auto [status, output] = runCli("check-config");
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("valid"), std::string::npos) << output;
}

TEST(CheckConfig, UnknownParameterKeyFailsWithFileLineAndKey) {
  TempConfig config;
  config.write("Default/modules.yaml", kDefaultModules);
  config.write("Scenarios/broken/modules.yaml", "providers:\n  SonarObstaclePercept: SonarModel\n");
  const auto file =
      config.write("Scenarios/broken/SonarModel.yaml", "max_range_m: 1.5\nmax_rnage_m: 2\n");
  const auto check = app::checkScenario(config.root(), "broken");
  EXPECT_FALSE(check.ok);
  EXPECT_NE(check.error.find(file.string() + ":2: key 'max_rnage_m': unknown key"),
            std::string::npos)
      << check.error;
  const auto [status, output] = runCli("check-config --config " + config.root().string());
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find(file.string() + ":2: key 'max_rnage_m'"), std::string::npos) << output;
}

TEST(CheckConfig, ParameterFileOfAModuleNotScheduledIsStillChecked) {
  TempConfig config;
  config.write("Default/modules.yaml", kDefaultModules);
  config.write("Scenarios/s/modules.yaml", "providers:\n  SonarObstaclePercept: off\n");
  config.write("Scenarios/s/SonarModel.yaml", "min_range_m: near\n");
  const auto check = app::checkScenario(config.root(), "s");
  EXPECT_FALSE(check.ok);
  EXPECT_NE(check.error.find("key 'min_range_m'"), std::string::npos) << check.error;
}

TEST(CheckConfig, WarnsWhenAScenarioFileDropsADefaultThatDiffersFromTheCode) {
  TempConfig config;
  config.write("Default/modules.yaml", kDefaultModules);
  config.write("Default/SonarModel.yaml", "max_range_m: 1.11\nmin_range_m: 0.2\n");
  config.write("Scenarios/s/modules.yaml", "providers:\n  SonarObstaclePercept: SonarModel\n");
  // Replaces Default's file whole: max_range_m falls back to the code's default, not 1.11.
  const auto file = config.write("Scenarios/s/SonarModel.yaml", "min_range_m: 0.3\n");
  const auto check = app::checkScenario(config.root(), "s");
  EXPECT_TRUE(check.ok) << check.error;  // a warning, not an error
  ASSERT_EQ(check.warnings.size(), 1u);
  EXPECT_NE(check.warnings[0].find(file.string() + ": 'max_range_m'"), std::string::npos)
      << check.warnings[0];
  EXPECT_NE(check.warnings[0].find("Default 1.11"), std::string::npos) << check.warnings[0];
  const auto [status, output] = runCli("check-config --config " + config.root().string());
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("warning " + file.string() + ": 'max_range_m'"), std::string::npos)
      << output;
  // A scenario file that keeps the key, or a Default that equals the code, warns of nothing.
  config.write("Scenarios/s/SonarModel.yaml", "min_range_m: 0.3\nmax_range_m: 1.11\n");
  EXPECT_TRUE(app::checkScenario(config.root(), "s").warnings.empty());
}

TEST(CheckConfig, TheKnownFieldStructureMustBeTheScenariosField) {
  TempConfig config;
  config.write("Default/modules.yaml",
               "boundary: [FrameInfo, MotionRequest, RobotPose, TrackedObstacles]\n");
  config.write("Scenarios/small/modules.yaml", "providers:\n  WalkRequest: PotentialFieldWalker\n");
  // The 2010-era field: 6 x 4 m inside a 0.5 m border, goals 1.4 m wide.
  config.write("Scenarios/small/scenario.yaml",
               "name: small\nduration_s: 10\nlocation:\n  field: {length_m: 6.0, width_m: 4.0, "
               "border_m: 0.5, goal_width_m: 1.4, penalty_area_width_m: 2.2, "
               "goal_area_width_m: 1.4}\nrobots:\n  - {id: 0, team: red, pose: [0, 0, 0]}\n");
  // The SPL field's edges, 5.2 x 3.7 m, which the walker's FieldStructureProvider reads.
  const auto spl = config.write("Default/FieldStructureProvider.yaml",
                                "goal_line_half_x_m: 4.5\nbarrier_half_x_m: 5.2\n");
  auto [status, output] = runCli("check-config --config " + config.root().string());
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find(spl.string() + ":2: key 'barrier_half_x_m': 5.2 does not match the "
                                       "scenario's field: the carpet's half length is 3.5"),
            std::string::npos)
      << output;
  // The scenario's own field file is valid; the goals are checked too, and 0 switches a
  // structure off.
  const auto own = config.write("Scenarios/small/FieldStructureProvider.yaml",
                                "barrier_half_x_m: 3.5\nbarrier_half_y_m: 0\n"
                                "goal_line_half_x_m: 3.0\ngoal_half_width_m: 0.75\n");
  std::tie(status, output) = runCli("check-config --config " + config.root().string());
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find(own.string() + ":4: key 'goal_half_width_m'"), std::string::npos) << output;
  config.write("Scenarios/small/FieldStructureProvider.yaml",
               "barrier_half_x_m: 3.5\nbarrier_half_y_m: 0\n"
               "goal_line_half_x_m: 3.0\ngoal_half_width_m: 0.7\n");
  std::tie(status, output) = runCli("check-config --config " + config.root().string());
  EXPECT_EQ(status, 0) << output;
  // Without a module that needs the structure, nothing holds it against the field.
  config.write("Scenarios/small/modules.yaml", "");
  config.write("Scenarios/small/FieldStructureProvider.yaml", "barrier_half_x_m: 9.0\n");
  std::tie(status, output) = runCli("check-config --config " + config.root().string());
  EXPECT_EQ(status, 0) << output;
}

TEST(CheckConfig, ParameterFileForAnUnknownModuleIsAnError) {
  TempConfig config;
  config.write("Default/modules.yaml", kDefaultModules);
  config.write("Scenarios/s/modules.yaml", "");
  config.write("Default/SonarModle.yaml", "min_range_m: 0.1\n");
  const auto check = app::checkScenario(config.root(), "s");
  EXPECT_FALSE(check.ok);
  EXPECT_NE(check.error.find("no module called 'SonarModle'"), std::string::npos) << check.error;
}

TEST(CheckConfig, ProviderCycleFailsWithThePath) {
  TempConfig config;
  config.write("Default/modules.yaml", "");
  config.write("Scenarios/loop/modules.yaml", "providers:\n  CheckCycleX: CheckCycleMakerX\n");
  const auto check = app::checkScenario(config.root(), "loop");
  EXPECT_FALSE(check.ok);
  EXPECT_NE(check.error.find("CheckCycleMakerX -> CheckCycleMakerY -> CheckCycleMakerX"),
            std::string::npos)
      << check.error;
}

TEST(CheckConfig, CommandLineRejectsBadArguments) {
  EXPECT_EQ(runCli("check-config --no-such-option").first, 2);
  EXPECT_EQ(runCli("no-such-command").first, 2);
  const auto [status, output] = runCli("check-config --help");
  EXPECT_EQ(status, 0);
  EXPECT_NE(output.find("--config"), std::string::npos);
}

}  // namespace
}  // namespace cuefusion
