#include <gtest/gtest.h>

#include "Framework/Error.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Tests/Support/TempConfig.h"

namespace cuefusion::sim2d {
namespace {

const char* const kValid = R"(name: t
duration_s: 10
robots:
  - id: 0
    team: red
    pose: [0, 0, 0]
    controller: {type: go_to_target}
    target: {x_m: 1, y_m: 0, radius_m: 0.3}
predicates:
  - {type: reach_target, robot: 0}
)";

/// Writes text as a scenario file and returns the ConfigError loading it raises.
ConfigError loadError(const std::string& text) {
  const test::TempConfig dir;  // removed on return
  const auto file = dir.write("scenario.yaml", text);
  try {
    (void)loadScenarioFile(file);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ConfigError("", 0, "", "");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ScenarioErrors, ValidFileLoadsWithDefaults) {
  const test::TempConfig dir;
  const ScenarioSettings s = loadScenarioFile(dir.write("scenario.yaml", kValid));
  ASSERT_EQ(s.robots.size(), 1U);
  EXPECT_TRUE(s.robots[0].has_target);
  EXPECT_EQ(s.robots[0].name, "robot0");
  EXPECT_DOUBLE_EQ(s.predicates[0].by_s, 10.0);
  EXPECT_DOUBLE_EQ(s.sonar.max_range_m, 1.5);
}

TEST(ScenarioErrors, UnknownKeyNamesFileLineAndKey) {
  const ConfigError e =
      loadError(replaced(kValid, "duration_s: 10\n", "duration_s: 10\nspeed: 3\n"));
  EXPECT_NE(e.file().find("scenario.yaml"), std::string::npos);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "speed");
}

TEST(ScenarioErrors, UnknownNestedKeyIsLocated) {
  const ConfigError e =
      loadError(replaced(kValid, "    team: red\n", "    team: red\n    colour: 3\n"));
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(e.key().find("colour"), std::string::npos);
}

TEST(ScenarioErrors, WrongTypeNamesTheKey) {
  const ConfigError e = loadError(replaced(kValid, "duration_s: 10", "duration_s: long"));
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "duration_s");
}

TEST(ScenarioErrors, MissingRequiredKeys) {
  EXPECT_EQ(loadError(replaced(kValid, "duration_s: 10\n", "")).key(), "duration_s");
  EXPECT_EQ(loadError(replaced(kValid, "    pose: [0, 0, 0]\n", "")).key(), "robots[0].pose");
}

TEST(ScenarioErrors, InvalidValuesAreLocated) {
  const ConfigError team = loadError(replaced(kValid, "team: red", "team: green"));
  EXPECT_EQ(team.key(), "robots[0].team");
  EXPECT_EQ(team.line(), 5);
  EXPECT_EQ(loadError(replaced(kValid, "pose: [0, 0, 0]", "pose: [0, 0]")).key(), "robots[0].pose");
  EXPECT_EQ(loadError(replaced(kValid, "type: go_to_target", "type: fly")).key(),
            "robots[0].controller.type");
  EXPECT_EQ(loadError(replaced(kValid, "    target: {x_m: 1, y_m: 0, radius_m: 0.3}\n", "")).key(),
            "robots[0].target");
  EXPECT_EQ(loadError(replaced(kValid, "robot: 0}", "robot: 4}")).key(), "predicates[0].robot");
  EXPECT_EQ(loadError(replaced(kValid, "type: reach_target", "type: win")).key(),
            "predicates[0].type");
  EXPECT_EQ(loadError(replaced(kValid, "duration_s: 10\n",
                               "duration_s: 10\nsonar: {no_echo_reading_m: 1.0}\n"))
                .key(),
            "sonar.no_echo_reading_m");  // would read as an obstacle within range
}

TEST(ScenarioErrors, MalformedYamlAndMissingFile) {
  const ConfigError e = loadError("robots: [\n");
  EXPECT_GT(e.line(), 0);
  EXPECT_THROW((void)resolveScenario("/nonexistent", "no-such-scenario"), ConfigError);
}

}  // namespace
}  // namespace cuefusion::sim2d
