// experiment navigation --baseline-config: the same seeds under two configs, compared seed by
// seed, end to end through the executable.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <unistd.h>

#include "Tests/Support/RunCuefusion.h"

namespace cuefusion::app {
namespace {

const std::string kConfig = std::string(CUEFUSION_SOURCE_DIR) + "/Config";
constexpr int kTrials = 20;

/// The fused policy's JSON of `experiment navigation` on crossing-dense seeds 101..120.
nlohmann::json fused(const std::string& config, const std::string& baseline = "") {
  const auto [status, output] =
      test::runCuefusion("experiment navigation --config " + config + " --trials " +
                         std::to_string(kTrials) + " --seed 101 --policies fused --json --quiet" +
                         (baseline.empty() ? "" : " --baseline-config " + baseline));
  EXPECT_EQ(status, 0) << output;
  return nlohmann::json::parse(output)["policies"]["fused"];
}

long collisions(const nlohmann::json& policy) {
  return std::lround(policy["collision_rate"]["mean"].get<double>() * kTrials);
}

TEST(NavigationPaired, AgainstItselfNoTrialDiffers) {
  const auto policy = fused(kConfig, kConfig);
  const auto& paired = policy["paired"];
  EXPECT_EQ(paired["baseline_collisions"].get<long>(), collisions(policy));
  EXPECT_EQ(paired["only_baseline_collides"].get<int>(), 0);
  EXPECT_EQ(paired["only_this_collides"].get<int>(), 0);
  EXPECT_EQ(paired["only_baseline_reaches_goal"].get<int>(), 0);
  EXPECT_EQ(paired["only_this_reaches_goal"].get<int>(), 0);
  EXPECT_EQ(paired["z"].get<double>(), 0.0);
}

TEST(NavigationPaired, DiscordantTrialsAccountForTheDifferenceSeedBySeed) {
  // A baseline whose fused policy has no camera (a real behavioural change: the colour scheme
  // alone changes no outcome of these seeds since session 21).
  const auto copy = std::filesystem::temp_directory_path() /
                    ("cuefusion_paired_config_" + std::to_string(getpid()));
  std::filesystem::remove_all(copy);
  std::filesystem::copy(kConfig, copy, std::filesystem::copy_options::recursive);
  const auto file = copy / "Scenarios" / "navigation-fused" / "modules.yaml";
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  std::string yaml = text.str();
  for (const std::string scheme : {"ColorObstaclePercept", "FeatureObstaclePercept"}) {
    const std::string key = scheme + ": PerceptOracle";
    const auto at = yaml.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    yaml.replace(at, key.size(), scheme + ": off");
  }
  std::ofstream(file) << yaml;

  const auto policy = fused(kConfig, copy.string());
  const auto baseline_alone = fused(copy.string());
  std::filesystem::remove_all(copy);
  const auto& paired = policy["paired"];
  // The baseline trials are the ones --config BASELINE runs on the same seeds.
  EXPECT_EQ(paired["baseline_collisions"].get<long>(), collisions(baseline_alone));
  EXPECT_EQ(paired["only_this_collides"].get<int>() - paired["only_baseline_collides"].get<int>(),
            collisions(policy) - collisions(baseline_alone));
  auto goals = [](const nlohmann::json& p) {
    return std::lround(p["goal_rate"]["mean"].get<double>() * kTrials);
  };
  const int goal_only_baseline = paired["only_baseline_reaches_goal"].get<int>();
  const int goal_only_this = paired["only_this_reaches_goal"].get<int>();
  EXPECT_EQ(goal_only_this - goal_only_baseline, goals(policy) - goals(baseline_alone));
  const int only_baseline = paired["only_baseline_collides"].get<int>();
  const int only_this = paired["only_this_collides"].get<int>();
  const int discordant = only_baseline + only_this;
  // On these seeds the camera changes at least one trial's outcome (a collision or a goal),
  // so a baseline run with the wrong config would show here.
  EXPECT_GT(discordant + goal_only_baseline + goal_only_this, 0);
  const double z = discordant > 0 ? (only_baseline - only_this) / std::sqrt(discordant) : 0.0;
  EXPECT_NEAR(paired["z"].get<double>(), z, 1e-12);
}

}  // namespace
}  // namespace cuefusion::app
