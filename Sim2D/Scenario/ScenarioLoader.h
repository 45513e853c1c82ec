#pragma once
#include <filesystem>
#include <string>

#include "Framework/ConfigPaths.h"
#include "Sim2D/Scenario/ScenarioConfig.h"

namespace cuefusion::sim2d {

/// Where a scenario lives: its file and the ConfigPaths its robots' cognitions search.
struct ScenarioLocation {
  std::filesystem::path file;   ///< .../scenario.yaml
  std::string config_scenario;  ///< ConfigPaths::scenario (a name, or the absolute directory)
};

/// Resolves `cuefusion sim --scenario NAME|PATH`: a name under root/Scenarios, a scenario
/// directory, or a .yaml file. Throws ConfigError when nothing is there.
ScenarioLocation resolveScenario(const std::filesystem::path& config_root,
                                 const std::string& name_or_path);

/// Reads and validates a scenario file. Throws ConfigError naming file, line and key for
/// malformed YAML, unknown keys, wrong types, missing required keys and invalid values.
ScenarioSettings loadScenarioFile(const std::filesystem::path& file);

/// The scenario file of a config scenario directory, validated (for check-config).
void validateScenarioDirectory(const ConfigPaths& paths);

}  // namespace cuefusion::sim2d
