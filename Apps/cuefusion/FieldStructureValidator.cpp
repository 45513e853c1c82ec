// check-config: the field structure the robot knows (FieldStructureProvider.yaml: carpet
// edges, goal posts and nets; SonarModel ignores their echoes, PotentialFieldWalker keeps
// clear of them) must be the field the scenario's Sim2D location builds. Otherwise the robot
// avoids walls and goals that are not there, walks into those that are and takes their echoes
// for robots, and nothing says so: the structure and the scenario's field are two files.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "Apps/Common/ConfigCheck.h"
#include "Framework/Error.h"
#include "Framework/Parameters.h"
#include "Framework/ProviderSelection.h"
#include "Framework/Scheduler.h"
#include "Modules/Modeling/FieldStructureProvider/FieldStructureProvider.h"
#include "Sim2D/Camera/FieldGeometry.h"
#include "Sim2D/Scenario/ScenarioLoader.h"

namespace cuefusion::app {
namespace {

/// Throws a ConfigError at `key` of `file` unless `value` is `expected` (or 0 where that
/// switches the structure off).
void expectField(const std::filesystem::path& file, const YAML::Node& yaml, const std::string& key,
                 double value, double expected, const std::string& what, bool zero_allowed) {
  if (std::abs(value - expected) <= 1e-9 || (zero_allowed && value == 0.0)) return;
  const YAML::Node node = yaml.IsMap() ? yaml[key] : YAML::Node();
  const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
  std::ostringstream message;
  message << value << " does not match the scenario's field: " << what << " is " << expected
          << (zero_allowed ? " (or 0: none)" : "");
  throw ConfigError(file.string(), line, key, message.str());
}

void validateFieldStructure(const ConfigPaths& paths) {
  const auto scenario_file = paths.scenarioDir() / "scenario.yaml";
  if (!std::filesystem::exists(scenario_file)) return;
  const Schedule schedule = buildSchedule(loadProviderSelection(paths));
  const bool known = std::any_of(schedule.modules.begin(), schedule.modules.end(), [](auto& m) {
    return m.module->name() == "FieldStructureProvider";
  });
  if (!known) return;
  const sim2d::ScenarioSettings scenario = sim2d::loadScenarioFile(scenario_file);
  const auto file = paths.find("FieldStructureProvider.yaml");
  FieldStructureProviderParameters p;
  YAML::Node yaml;
  if (file) {
    yaml = loadYamlFile(file->string());
    ParameterReader::read(yaml, file->string(), p);
  }
  const std::filesystem::path where =
      file ? *file : paths.root / "Default" / "FieldStructureProvider.yaml";
  const KnownFieldStructure& s = p.structure;
  const sim2d::FieldDimensions& f = scenario.location.field;
  const Eigen::Vector2d carpet = sim2d::carpetHalfExtents(f);  // where Sim2D puts the barrier
  expectField(where, yaml, "barrier_half_x_m", s.barrier_half_x_m, carpet.x(),
              "the carpet's half length", true);
  expectField(where, yaml, "barrier_half_y_m", s.barrier_half_y_m, carpet.y(),
              "the carpet's half width", true);
  if (!scenario.location.goals) {
    expectField(where, yaml, "goal_line_half_x_m", s.goal_line_half_x_m, 0.0,
                "the scenario has no goals, so this", false);
    return;
  }
  expectField(where, yaml, "goal_line_half_x_m", s.goal_line_half_x_m, 0.5 * f.length_m,
              "the goal line's distance from the centre", true);
  if (s.goal_line_half_x_m == 0.0) return;
  expectField(where, yaml, "goal_half_width_m", s.goal_half_width_m, 0.5 * f.goal_width_m,
              "half the goal's width", false);
  expectField(where, yaml, "goal_depth_m", s.goal_depth_m, f.goal_depth_m, "the goal's depth",
              false);
  expectField(where, yaml, "goal_post_radius_m", s.goal_post_radius_m, 0.5 * f.goal_post_diameter_m,
              "the post's radius", false);
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_SCENARIO_VALIDATOR(FieldStructure, cuefusion::app::validateFieldStructure)
