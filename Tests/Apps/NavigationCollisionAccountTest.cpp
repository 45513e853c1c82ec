// experiment navigation's account of robot collisions, end to end through the executable.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include <unistd.h>

#include "Tests/Support/RunCuefusion.h"

namespace cuefusion::app {
namespace {

TEST(NavigationCollisionAccount, WalkingStraightEveryRobotContactIsUntracked) {
  // Policy none has no tracker: every robot it touches was never tracked.
  const auto err = std::filesystem::temp_directory_path() /
                   ("cuefusion_collision_account_" + std::to_string(getpid()) + ".err");
  const std::string config = std::string(CUEFUSION_SOURCE_DIR) + "/Config";
  const auto [status, output] = test::runCuefusion(
      "experiment navigation --config " + config +
      " --trials 10 --seed 101 --policies none --per-trial --json --quiet 2>" + err.string());
  ASSERT_EQ(status, 0) << output;
  const auto json = nlohmann::json::parse(output);
  const auto& none = json["policies"]["none"];
  const auto collisions = std::lround(none["collision_rate"]["mean"].get<double>() * 10.0);
  const auto& robots = none["robot_collisions"];
  const int sides =
      robots["ahead"].get<int>() + robots["beside"].get<int>() + robots["behind"].get<int>();
  ASSERT_GE(collisions, 5) << "walking straight through crossing-dense collides in most trials";
  EXPECT_GE(sides, 1);
  EXPECT_LE(sides, collisions);
  EXPECT_EQ(robots["untracked_1s"].get<int>(), sides);
  EXPECT_LE(robots["too_near_1s"].get<int>(), sides);

  std::ifstream lines(err);
  int robot_lines = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("COLLISION") == std::string::npos || line.find("with robot") == std::string::npos)
      continue;
    ++robot_lines;
    EXPECT_NE(line.find("never tracked"), std::string::npos) << line;
    EXPECT_NE(line.find("inside the camera's near edge for"), std::string::npos) << line;
  }
  EXPECT_EQ(robot_lines, sides);
  std::filesystem::remove(err);
}

}  // namespace
}  // namespace cuefusion::app
