// Scenario tests: robot 0 crosses the field among five random walkers with the safe-navigation
// pipeline (BehaviorControl -> PotentialFieldWalker over ObstacleModel's tracks, oracle
// vision percepts, simulated sonar) and must reach its goal without any collision.
#include <gtest/gtest.h>

#include "Framework/ConfigPaths.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion {
namespace {

class CrossingOracle : public ::testing::TestWithParam<int> {};

// DISABLED: this is issue 5's acceptance test and it fails today (at 195306f seeds 1-3 pass;
// 4 and 5 do not reach the goal by 60 s, 5 also collides; docs/results-navigation.md).
// It stays as it is, unloosened, and is enabled by removing the prefix once the fused
// pipeline passes it (it costs about 0.4 s of CPU for the five seeds). Run it with
// `build/r/bin/test_scenarios --gtest_also_run_disabled_tests`.
TEST_P(CrossingOracle, DISABLED_ReachesGoalWithoutCollision) {
  const auto root = defaultConfigRoot();
  const auto location = sim2d::resolveScenario(root, "crossing-oracle");
  sim2d::SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  options.seed = static_cast<std::uint64_t>(GetParam());
  sim2d::Simulator sim(sim2d::loadScenarioFile(location.file), options);
  ASSERT_NE(sim.cognition(0), nullptr);
  sim.run();
  for (const auto& p : sim.evaluatePredicates())
    EXPECT_TRUE(p.passed) << "seed " << GetParam() << ": " << p.predicate.type << ": " << p.detail;
  const auto& record = sim.records().front();
  EXPECT_EQ(record.collisions(), 0);
  EXPECT_GT(record.min_clearance_m, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Seeds, CrossingOracle, ::testing::Values(1, 2, 3, 4, 5));

}  // namespace
}  // namespace cuefusion
