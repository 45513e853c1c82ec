// experiment seeds: each run is the scenario's own run for that seed (as `sim` makes it), the
// counts are those of the runs, and threads do not change the output.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "Tests/Support/RunCuefusion.h"

namespace cuefusion::app {
namespace {

const std::string kConfig = " --config " + std::string(CUEFUSION_SOURCE_DIR) + "/Config";

nlohmann::json seeds(const std::string& options) {
  const auto [status, text] =
      test::runCuefusion("experiment seeds" + kConfig + " --quiet --json " + options);
  EXPECT_EQ(status, 0) << text;
  return nlohmann::json::parse(text);
}

TEST(ExperimentSeeds, EachRunIsTheScenariosRunForThatSeed) {
  const nlohmann::json out = seeds("--scenario crossing-oracle --seed 2 --trials 2 --duration 20");
  ASSERT_EQ(out["runs"].size(), 2U);
  for (int i = 0; i < 2; ++i) {
    const int seed = 2 + i;
    const auto [status, text] = test::runCuefusion(
        "sim" + kConfig + " --scenario crossing-oracle --duration 20 --quiet --json --out " +
        std::string(::testing::TempDir()) + "seeds_sim --seed " + std::to_string(seed));
    ASSERT_EQ(status, 0) << text;
    nlohmann::json sim = nlohmann::json::parse(text);
    sim.erase("wall_time_s");
    sim.erase("realtime_factor");
    EXPECT_EQ(out["runs"][static_cast<std::size_t>(i)], sim) << "seed " << seed;
  }
}

TEST(ExperimentSeeds, CountsTheSeedsThatFailEachPredicate) {
  // 5 s is too short to cross the field: every run misses its goal, and nothing else fails
  // before the robots meet.
  const nlohmann::json out = seeds("--scenario crossing-oracle --seed 1 --trials 3 --duration 5");
  EXPECT_EQ(out["passed"], 0);
  EXPECT_EQ(out["failed_seeds"]["reach_target"], nlohmann::json::array({1, 2, 3}));
  EXPECT_EQ(out["failed_seeds"].size(), 1U) << out["failed_seeds"].dump();
  int passed = 0;
  for (const auto& run : out["runs"]) passed += run["passed"].get<bool>() ? 1 : 0;
  EXPECT_EQ(out["passed"], passed);
  EXPECT_GT(out["mean_min_clearance_m"].get<double>(), 0.0);
}

TEST(ExperimentSeeds, ThreadsDoNotChangeTheOutputAndBadOptionsAreNamed) {
  const std::string options = "--scenario crossing-oracle --seed 4 --trials 3 --duration 15";
  EXPECT_EQ(seeds(options + " --jobs 2"), seeds(options + " --jobs 1"));
  const auto [jobs_status, jobs] = test::runCuefusion("experiment seeds --jobs 0 2>&1");
  EXPECT_NE(jobs_status, 0);
  EXPECT_NE(jobs.find("--jobs must be >= 1"), std::string::npos) << jobs;
  const auto [duration_status, duration] =
      test::runCuefusion("experiment seeds --duration -1 2>&1");
  EXPECT_NE(duration_status, 0);
  EXPECT_NE(duration.find("--duration must be > 0"), std::string::npos) << duration;
}

}  // namespace
}  // namespace cuefusion::app
