#pragma once
#include <memory>
#include <string>
#include <vector>

#include "Framework/Module.h"
#include "Framework/ProviderSelection.h"

namespace cuefusion {

/// A module instance in execution order with the outputs it was selected for.
struct ScheduledModule {
  std::unique_ptr<ModuleBase> module;
  std::vector<const ModuleBase::Output*> outputs;  ///< enabled outputs only
};

/// The result of scheduling: modules in an order that honours every Requires edge.
struct Schedule {
  std::vector<ScheduledModule> modules;
  std::vector<std::string> boundary;  ///< representations filled from outside
  std::vector<std::string> off;       ///< representations nobody provides (stay empty)
};

/// Builds the provider graph from a selection and sorts it. Throws ScheduleError naming the
/// problem: a cycle (with its path), a missing provider (and who requires it), two providers
/// for one representation, or an unknown module or representation name.
Schedule buildSchedule(const ProviderSelection& selection);

}  // namespace cuefusion
