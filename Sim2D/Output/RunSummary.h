#pragma once
#include <nlohmann/json.hpp>

#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::sim2d {

/// summary.json of a run: scenario, seed, times, passed, per-robot safety metrics and the
/// predicates. Everything but wall_time_s and realtime_factor depends only on the run.
nlohmann::json runSummary(const Simulator& sim, const std::string& scenario_name,
                          double wall_time_s);

/// One frame's ground truth as JSON (frames.json entries).
nlohmann::json groundTruthJson(const GroundTruth& truth);

}  // namespace cuefusion::sim2d
