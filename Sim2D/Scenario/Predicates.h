#pragma once
#include <string>
#include <vector>

#include "Sim2D/Scenario/ScenarioConfig.h"
#include "Sim2D/SimRecord.h"

namespace cuefusion::sim2d {

/// One predicate's outcome.
struct PredicateResult {
  PredicateSettings predicate;
  bool passed = false;
  std::string detail;  ///< what was measured, for people
};

/// Evaluates every predicate of the scenario against the run's records.
std::vector<PredicateResult> evaluatePredicates(const ScenarioSettings& scenario,
                                                const std::vector<RobotRecord>& records);

/// First time (<= by_s) the robot's centre was inside the zone, or a negative value.
double firstTimeInside(const RobotRecord& record, const TargetZone& zone, double by_s);

}  // namespace cuefusion::sim2d
