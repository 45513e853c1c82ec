#pragma once
#include <nlohmann/json.hpp>

#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::sim2d {

/// What a run's outcome is: scenario, seed, simulated time, passed, per-robot safety metrics and
/// the predicates. Depends only on the run (the same seed and config give the same bytes).
nlohmann::json runOutcome(const Simulator& sim, const std::string& scenario_name);

/// summary.json of a run: runOutcome plus the wall-clock fields wall_time_s and realtime_factor.
nlohmann::json runSummary(const Simulator& sim, const std::string& scenario_name,
                          double wall_time_s);

/// One frame's ground truth as JSON (frames.json entries).
nlohmann::json groundTruthJson(const GroundTruth& truth);

}  // namespace cuefusion::sim2d
