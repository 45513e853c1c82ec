#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "Sim2D/Scenario/ScenarioConfig.h"

namespace cuefusion::sim2d {

/// Distance from a point to a box obstacle's footprint (0 inside), field frame.
inline double distanceToBox(const Eigen::Vector2d& point_m, const ObstacleSettings& box) {
  const double c = std::cos(box.pose[2]);
  const double s = std::sin(box.pose[2]);
  const Eigen::Vector2d d(point_m.x() - box.pose[0], point_m.y() - box.pose[1]);
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const double ex = std::max(0.0, std::abs(local.x()) - 0.5 * box.size_m[0]);
  const double ey = std::max(0.0, std::abs(local.y()) - 0.5 * box.size_m[1]);
  return std::hypot(ex, ey);
}

}  // namespace cuefusion::sim2d
