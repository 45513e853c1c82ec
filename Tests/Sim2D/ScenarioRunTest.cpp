#include <gtest/gtest.h>

#include <filesystem>

#include "Framework/ConfigPaths.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/SonarData.h"
#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/Output/RunSummary.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::sim2d {
namespace {

/// The summary without the wall-clock fields.
std::string runDump(const std::string& scenario, std::uint64_t seed, double duration_s) {
  const auto root = defaultConfigRoot();
  const ScenarioLocation location = resolveScenario(root, scenario);
  SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  options.seed = seed;
  options.duration_s = duration_s;
  options.camera = false;
  Simulator sim(loadScenarioFile(location.file), options);
  sim.run();
  return runOutcome(sim, scenario).dump();
}

TEST(Determinism, SameSeedGivesIdenticalSummaryOtherSeedDiffers) {
  const std::string a = runDump("crossing", 7, 12.0);
  const std::string b = runDump("crossing", 7, 12.0);
  const std::string c = runDump("crossing", 8, 12.0);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

class ShippedScenario : public testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, LoadsAndRunsAFewSecondsWithItsCognitions) {
  const auto root = defaultConfigRoot();
  const ScenarioLocation location = resolveScenario(root, GetParam());
  const ScenarioSettings settings = loadScenarioFile(location.file);
  SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  options.duration_s = 3.0;
  options.camera = false;
  Simulator sim(settings, options);
  sim.run();
  EXPECT_NEAR(sim.time_s(), 3.0, 1e-9);
  EXPECT_EQ(sim.cycle(), 90);
  ASSERT_EQ(sim.records().size(), settings.robots.size());
  for (std::size_t i = 0; i < settings.robots.size(); ++i) {
    EXPECT_EQ(sim.records()[i].trajectory.size(), 91U);
    EXPECT_EQ(sim.cognition(settings.robots[i].id) != nullptr, settings.robots[i].cognition);
  }
  const auto summary = runSummary(sim, GetParam(), 1.0);
  EXPECT_EQ(summary["robots"].size(), settings.robots.size());
  EXPECT_EQ(summary["predicates"].size(), settings.predicates.size());
}

INSTANTIATE_TEST_SUITE_P(Sim2D, ShippedScenario,
                         testing::Values("crossing", "office", "match", "training"));

TEST(ShippedScenarios, EveryScenarioFileUnderConfigLoads) {
  const auto root = defaultConfigRoot();
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root / "Scenarios")) {
    const auto file = entry.path() / "scenario.yaml";
    if (!std::filesystem::exists(file)) continue;
    EXPECT_NO_THROW((void)loadScenarioFile(file)) << file;
    ++loaded;
  }
  EXPECT_GE(loaded, 4);
}

TEST(Cognition, BoundaryRepresentationsAreFilledEachCycle) {
  const auto root = defaultConfigRoot();
  const ScenarioLocation location = resolveScenario(root, "match");
  SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  options.camera = false;
  Simulator sim(loadScenarioFile(location.file), options);
  for (int i = 0; i < 5; ++i) sim.runCycle();
  Cognition* cognition = sim.cognition(3);
  ASSERT_NE(cognition, nullptr);
  Blackboard& bb = cognition->blackboard();
  EXPECT_EQ(bb.get<FrameInfo>().cycle, 4);
  EXPECT_NEAR(bb.get<FrameInfo>().time_s, 4 * Simulator::kCycle_s, 1e-12);
  const GroundTruth& truth = bb.get<GroundTruth>();
  EXPECT_TRUE(truth.valid);
  EXPECT_EQ(truth.obstacles.size(), 9U);  // the other nine robots
  EXPECT_TRUE(bb.get<SonarData>().updated);
}

}  // namespace
}  // namespace cuefusion::sim2d
