#pragma once
// Equal sectors around the robot, as TrackedObstacles::direction_unseen_s reports them: sector
// k of n covers bearings [-pi + k * 2 pi / n, -pi + (k + 1) * 2 pi / n).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion {

/// The index of the sector (of `sectors`, at least 1) holding this bearing; 0 for a
/// non-finite bearing.
inline int directionSector(double bearing_rad, int sectors) {
  const int n = std::max(1, sectors);
  if (!std::isfinite(bearing_rad)) return 0;
  const double share = (normalizeAngle(bearing_rad) + std::numbers::pi) / (2.0 * std::numbers::pi);
  return std::clamp(static_cast<int>(std::floor(share * n)), 0, n - 1);
}

/// The bearing at the centre of sector k (of `sectors`, at least 1).
inline double directionSectorCentre(int k, int sectors) {
  const int n = std::max(1, sectors);
  return -std::numbers::pi + (k + 0.5) * 2.0 * std::numbers::pi / n;
}

}  // namespace cuefusion
