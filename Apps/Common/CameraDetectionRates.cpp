#include "Apps/Common/CameraDetectionRates.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Framework/Math/Pose2DMath.h"
#include "Modules/Infrastructure/PerceptOracle/PerceptOracle.h"

namespace cuefusion::app {

CameraRateTally::CameraRateTally(std::vector<double> bin_edges_m, CameraRateGates gates)
    : edges_(std::move(bin_edges_m)), gates_(gates) {
  if (edges_.size() < 2 || !std::is_sorted(edges_.begin(), edges_.end()) ||
      std::adjacent_find(edges_.begin(), edges_.end()) != edges_.end())
    throw std::invalid_argument("camera rate bins need at least two ascending edges");
  cells_.resize(2 * bins());
}

bool CameraRateTally::matches(const ImageObstacle& p, const GroundTruthObstacle& o) const {
  const double gate_m = std::max(gates_.min_distance_gate_m, gates_.distance_gate * o.distance_m);
  return std::abs(normalizeAngle(p.bearing_rad - o.bearing_rad)) < gates_.bearing_gate_rad &&
         std::abs(p.distance_m - o.distance_m) < gate_m;
}

void CameraRateTally::add(const GroundTruth& truth, double head_yaw_rad,
                          const std::vector<ImageObstacle>& color,
                          const std::vector<ImageObstacle>& feature) {
  if (!truth.valid) return;
  ++cycles_;
  int scheme_index = 0;
  for (const auto* percepts : {&color, &feature}) {
    for (const ImageObstacle& p : *percepts) {
      const bool matched =
          std::any_of(truth.obstacles.begin(), truth.obstacles.end(),
                      [&](const GroundTruthObstacle& o) { return o.is_robot && matches(p, o); });
      if (!matched) ++unmatched_[static_cast<std::size_t>(scheme_index)];
    }
    ++scheme_index;
  }
  for (const GroundTruthObstacle& o : truth.obstacles) {
    if (!o.is_robot) continue;
    if (std::abs(normalizeAngle(o.bearing_rad - head_yaw_rad)) > gates_.half_fov_rad) continue;
    const auto upper = std::upper_bound(edges_.begin(), edges_.end(), o.distance_m);
    if (upper == edges_.begin() || upper == edges_.end()) continue;
    const auto bin = static_cast<std::size_t>(upper - edges_.begin() - 1);
    CameraRateCell& cell = cells_[2 * bin + (hiddenBehindNearer(o, truth.obstacles) ? 1 : 0)];
    ++cell.robots;
    int scheme = 0;
    for (const auto* percepts : {&color, &feature}) {
      double best = -1.0;  // the matching percept's |relative error|, -1: none matched
      for (const ImageObstacle& p : *percepts) {
        if (!matches(p, o)) continue;
        const double error = std::abs(p.distance_m / o.distance_m - 1.0);
        if (best < 0.0 || error < best) best = error;
      }
      if (best >= 0.0) {
        ++cell.detected[static_cast<std::size_t>(scheme)];
        cell.relative_error_sum[static_cast<std::size_t>(scheme)] += best;
      }
      ++scheme;
    }
  }
}

void CameraRateTally::merge(const CameraRateTally& other) {
  if (other.edges_ != edges_) throw std::invalid_argument("camera rate tallies with other bins");
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    cells_[i].robots += other.cells_[i].robots;
    for (std::size_t s = 0; s < 2; ++s) {
      cells_[i].detected[s] += other.cells_[i].detected[s];
      cells_[i].relative_error_sum[s] += other.cells_[i].relative_error_sum[s];
    }
  }
  cycles_ += other.cycles_;
  for (std::size_t s = 0; s < 2; ++s) unmatched_[s] += other.unmatched_[s];
}

}  // namespace cuefusion::app
