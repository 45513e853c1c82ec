#pragma once
// Camera percepts for tests of what reads them: an image obstacle at a distance and bearing.

#include "Representations/Perception/ImageObstacle.h"

namespace cuefusion::test {

/// An ImageObstacle that puts an obstacle `distance_m` away at `bearing_rad` (robot frame).
inline ImageObstacle imageObstacleAt(double distance_m, double bearing_rad) {
  ImageObstacle o;
  o.distance_m = distance_m;
  o.bearing_rad = bearing_rad;
  return o;
}

}  // namespace cuefusion::test
