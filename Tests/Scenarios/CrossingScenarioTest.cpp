// Scenario tests: robot 0 crosses the field among five random walkers with the safe-navigation
// pipeline (BehaviorControl -> PotentialFieldWalker over ObstacleModel's tracks, simulated
// sonar, and oracle or rendered-image vision percepts) and must reach its goal without any
// collision.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "Framework/ConfigPaths.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion {
namespace {

/// Runs a committed scenario file for its whole duration with one config scenario's modules.
std::unique_ptr<sim2d::Simulator> runScenario(const std::string& scenario,
                                              const std::string& config_scenario, int seed) {
  const auto root = defaultConfigRoot();
  const auto location = sim2d::resolveScenario(root, scenario);
  sim2d::SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = config_scenario.empty() ? location.config_scenario : config_scenario;
  options.seed = static_cast<std::uint64_t>(seed);
  auto sim = std::make_unique<sim2d::Simulator>(sim2d::loadScenarioFile(location.file), options);
  if (sim->cognition(0) != nullptr) sim->run();
  return sim;
}

/// Robot 0 ran its cognition and passed every scenario predicate (goal, no collision,
/// clearance), and its footprint never touched anything.
void expectEveryPredicateAndNoContact(sim2d::Simulator& sim, int seed) {
  ASSERT_NE(sim.cognition(0), nullptr);
  for (const auto& p : sim.evaluatePredicates())
    EXPECT_TRUE(p.passed) << "seed " << seed << ": " << p.predicate.type << ": " << p.detail;
  const auto& record = sim.records().front();
  EXPECT_EQ(record.collisions(), 0) << "seed " << seed;
  EXPECT_GT(record.min_clearance_m, 0.0) << "seed " << seed;
}

class CrossingOracle : public ::testing::TestWithParam<int> {};

// Issue 5's acceptance test on the oracle percepts (the full pipeline's is CrossingFullPipeline
// below). Enabled at 4e043c8, where all five seeds pass every predicate
// (minimum clearances 0.44 / 0.09 / 0.05 / 0.37 / 0.06 m; about 0.2 s of CPU for the five); the
// 100-trial rates in docs/results-navigation.md say how often other seeds fail.
TEST_P(CrossingOracle, ReachesGoalWithoutCollision) {
  expectEveryPredicateAndNoContact(*runScenario("crossing-oracle", "", GetParam()), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Seeds, CrossingOracle, ::testing::Values(1, 2, 3, 4, 5));

class CrossingFullPipeline : public ::testing::TestWithParam<int> {};

// Issue 5's acceptance test as the issue names it: `crossing` with the whole pipeline -- rendered
// 640x480 frames, ColorMap, MSER-SIFT, simulated sonar, ObstacleModel, PotentialFieldWalker --
// what `make demo` runs for seed 1. About 55 s of CPU per seed. Added in session 8, where all
// five pass every predicate (minimum clearances 0.31 / 0.20 / 0.14 / 0.35 / 0.14 m); of seeds
// 1-31, 27 pass (24 before session 8's VC upper bounds and camera minimum range; docs/
// results-navigation.md, Session 8). A single seed can flip with any change to the walker or
// the percepts: read a failure against those 31-seed rates.
TEST_P(CrossingFullPipeline, ReachesGoalWithoutCollision) {
  expectEveryPredicateAndNoContact(*runScenario("crossing", "", GetParam()), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Seeds, CrossingFullPipeline, ::testing::Values(1, 2, 3, 4, 5));

class DenseWithPerfectKnowledge : public ::testing::TestWithParam<int> {};

// The walker and head of the fused policy on ObstacleOracle's perfect obstacle knowledge
// (policy `oracle`) in crossing-dense, the navigation experiment's default scene: what
// perception would have to give for zero collisions. Seeds 1-5 as above; over 300 seeds it
// touches a walker in about 1 % (docs/results-navigation.md, Session 5).
TEST_P(DenseWithPerfectKnowledge, DoesNotTouchAnything) {
  const auto sim = runScenario("crossing-dense", "navigation-oracle", GetParam());
  ASSERT_NE(sim->cognition(0), nullptr);
  const auto& record = sim->records().front();
  EXPECT_EQ(record.collisions(), 0) << "seed " << GetParam();
  EXPECT_GT(record.min_clearance_m, 0.0) << "seed " << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Seeds, DenseWithPerfectKnowledge, ::testing::Values(1, 2, 3, 4, 5));

}  // namespace
}  // namespace cuefusion
