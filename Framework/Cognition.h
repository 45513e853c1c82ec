#pragma once
#include <string>
#include <vector>

#include "Framework/Blackboard.h"
#include "Framework/ConfigPaths.h"
#include "Framework/ModuleTiming.h"
#include "Framework/Scheduler.h"

namespace cuefusion {

/// One robot's cognition: its blackboard, its scheduled modules and their timing.
/// Several instances in one process share nothing.
class Cognition {
 public:
  /// Loads the provider selection and every module's parameters along `paths`, schedules,
  /// binds and starts the modules. Throws ConfigError or ScheduleError.
  explicit Cognition(const ConfigPaths& paths, int robot_id = 0);

  /// Runs every scheduled module once, in order, then remembers the cycle for Uses<>.
  void runCycle();

  Blackboard& blackboard() { return blackboard_; }
  /// Per-module timing is on by default; off saves two clock readings per module.
  void setTimingEnabled(bool enabled) { measure_timing_ = enabled; }
  [[nodiscard]] const std::vector<ModuleTiming>& timing() const { return timing_; }
  [[nodiscard]] std::vector<std::string> order() const;
  [[nodiscard]] const Schedule& schedule() const { return schedule_; }
  /// The effective parameters of every module (YAML documents keyed by module name).
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> effectiveParameters() const;
  /// The parameter file each module read ("" when it kept its defaults).
  [[nodiscard]] const std::vector<std::string>& parameterFiles() const { return parameter_files_; }

 private:
  Blackboard blackboard_;
  Schedule schedule_;
  bool measure_timing_ = true;
  std::vector<ModuleTiming> timing_;
  std::vector<std::string> parameter_files_;
  /// Per scheduled module: its enabled outputs with their blackboard storage.
  std::vector<std::vector<std::pair<const ModuleBase::Output*, void*>>> bound_outputs_;
};

}  // namespace cuefusion
