#pragma once
#include <map>
#include <string>

#include "Framework/ConfigPaths.h"

namespace cuefusion {

/// Who provides one representation, and where that was said.
struct ProviderChoice {
  std::string provider;  ///< a module name, "default", "off" or "boundary"
  std::string file;
  int line = 0;
};

/// Representation name -> provider, from modules.yaml files (Default, then the scenario's,
/// then the robot's; later files override earlier ones per representation).
struct ProviderSelection {
  std::map<std::string, ProviderChoice> choices;
};

/// Reads and merges the modules.yaml files along the search path. The scenario's file must
/// exist when a scenario is named. Throws ConfigError / ScheduleError.
ProviderSelection loadProviderSelection(const ConfigPaths& paths);

/// Reads one modules.yaml file into `selection`, overriding earlier choices.
void mergeProviderFile(const std::string& file, ProviderSelection& selection);

}  // namespace cuefusion
