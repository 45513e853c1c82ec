#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "Framework/ConfigPaths.h"

namespace cuefusion::app {

/// The outcome of validating one scenario's configuration.
struct ScenarioCheck {
  std::string scenario;
  bool ok = false;
  std::string error;               ///< first problem found (file:line: key: what)
  std::vector<std::string> order;  ///< scheduled modules when ok
  /// Not errors: a scenario's or robot's module file that replaces Default's but leaves out
  /// keys whose code default differs from Default's value (file: key, code vs Default value).
  std::vector<std::string> warnings;
};

/// Extra validation of a scenario directory beyond modules and parameters (for example the
/// simulator's scenario.yaml); registered by the library that owns the file.
struct ScenarioValidator {
  using Check = void (*)(const ConfigPaths& paths);  ///< throws ConfigError
  ScenarioValidator(const char* name, Check check);
  const char* name;
  Check check;
  const ScenarioValidator* next;
};

/// Names of the scenario directories under root/Scenarios, sorted.
std::vector<std::string> listScenarios(const std::filesystem::path& root);

/// Validates one scenario: modules.yaml files, the provider graph, every parameter file along
/// its search path (also of modules it does not run) and the registered validators; warns of
/// module files that leave out keys Default/ sets otherwise than the code.
ScenarioCheck checkScenario(const std::filesystem::path& root, const std::string& scenario);

}  // namespace cuefusion::app

#define CUEFUSION_SCENARIO_VALIDATOR(id, check)                                                  \
  namespace {                                                                                    \
  [[maybe_unused]] const ::cuefusion::app::ScenarioValidator cuefusionValidator##id{#id, check}; \
  }
