#include "Sim2D/Scenario/Predicates.h"

#include <algorithm>
#include <cstdio>

namespace cuefusion::sim2d {

namespace {
std::string format(const char* pattern, double a, double b = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}
}  // namespace

double firstTimeInside(const RobotRecord& record, const TargetZone& zone, double by_s) {
  const Eigen::Vector2d centre(zone.x_m, zone.y_m);
  for (const auto& sample : record.trajectory) {
    if (sample.time_s > by_s) break;
    if ((sample.pose.translation_m - centre).norm() <= zone.radius_m) return sample.time_s;
  }
  return -1.0;
}

std::vector<PredicateResult> evaluatePredicates(const ScenarioSettings& scenario,
                                                const std::vector<RobotRecord>& records) {
  std::vector<PredicateResult> results;
  for (const auto& p : scenario.predicates) {
    PredicateResult result{p, false, ""};
    const auto record = std::find_if(records.begin(), records.end(),
                                     [&](const RobotRecord& r) { return r.id == p.robot; });
    const auto robot = std::find_if(scenario.robots.begin(), scenario.robots.end(),
                                    [&](const RobotSettings& r) { return r.id == p.robot; });
    if (record == records.end() || robot == scenario.robots.end()) {
      result.detail = "no such robot";
    } else if (p.type == "reach_target") {
      const TargetZone zone = p.has_zone ? p.zone : robot->target;
      const double t = firstTimeInside(*record, zone, p.by_s);
      result.passed = t >= 0.0;
      result.detail = result.passed ? format("inside at %.3f s (deadline %.3f s)", t, p.by_s)
                                    : format("not inside by %.3f s", p.by_s);
    } else if (p.type == "no_collision") {
      const int n = record->collisions();
      result.passed = n == 0;
      result.detail = format("%.0f collision(s)", n);
    } else if (p.type == "min_clearance") {
      result.passed = record->min_clearance_m >= p.min_m;
      result.detail =
          format("min clearance %.3f m (required %.3f m)", record->min_clearance_m, p.min_m);
    }
    results.push_back(result);
  }
  return results;
}

}  // namespace cuefusion::sim2d
