// experiment navigation --stand-at-goal: robot 0 stands at its goal until the scenario ends, as
// in the demo; contacts then are counted apart, end to end through the executable.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "Tests/Support/RunCuefusion.h"

namespace cuefusion::app {
namespace {

const std::string kConfig = std::string(CUEFUSION_SOURCE_DIR) + "/Config";
// Walking straight (policy none) reaches the goal in every crossing-dense trial and is then
// bumped while standing in some of these (2 of 5 when written).
const std::string kRun = "experiment navigation --config " + kConfig +
                         " --trials 5 --seed 1 --policies none,fused --json --quiet";

nlohmann::json run(const std::string& extra) {
  const auto [status, output] = test::runCuefusion(kRun + extra);
  EXPECT_EQ(status, 0) << output;
  return nlohmann::json::parse(output);
}

TEST(NavigationStanding, TheNavigationFiguresAreThoseWithoutStanding) {
  const nlohmann::json plain = run("");
  nlohmann::json standing = run(" --stand-at-goal");
  for (const char* policy : {"none", "fused"}) {
    auto& p = standing["policies"][policy];
    ASSERT_TRUE(p.contains("standing")) << policy;
    const long reached = std::lround(p["goal_rate"]["mean"].get<double>() * 5);
    EXPECT_EQ(p["standing"]["trials"].get<long>(), reached) << policy;
    p.erase("standing");
    EXPECT_FALSE(plain["policies"][policy].contains("standing"));
  }
  EXPECT_EQ(standing, plain);  // collisions, goals, clearance, tracking: all unchanged
}

TEST(NavigationStanding, ContactsWhileStandingAreCountedPerTrial) {
  const auto [status, output] =
      test::runCuefusion(kRun + " --stand-at-goal --per-trial 2>&1 >/dev/null");
  ASSERT_EQ(status, 0) << output;
  int touched = 0;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("navigation none") == std::string::npos) continue;
    if (line.find("touched while standing there") == std::string::npos) continue;
    ++touched;
    EXPECT_NE(line.find(": goal"), std::string::npos) << line;  // only after reaching it
  }
  const nlohmann::json json = run(" --stand-at-goal");
  const auto& standing = json["policies"]["none"]["standing"];
  EXPECT_GT(touched, 0);
  EXPECT_EQ(std::lround(standing["collision_rate"]["mean"].get<double>() *
                        standing["trials"].get<double>()),
            touched);
  // The trials stood from arrival to the scenario's 60 s.
  EXPECT_GT(standing["time_s"]["mean"].get<double>(), 0.0);
  EXPECT_LT(standing["time_s"]["mean"].get<double>(), 60.0);
}

}  // namespace
}  // namespace cuefusion::app
