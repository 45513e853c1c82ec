#pragma once
#include "Framework/Representation.h"

namespace cuefusion {

/// Scheme US: the nearest sonar obstacle; bearing known only as left / right / both.
struct SonarObstaclePercept {
  enum class Side { none, left, right, both };
  bool valid = false;
  double distance_m = 0.0;
  Side side = Side::none;
  double bearing_rad = 0.0;   ///< centre of the cone(s) that saw it
  int rejected_readings = 0;  ///< readings dropped this cycle (NaN, out of range, dropout)
};

CUEFUSION_REPRESENTATION(SonarObstaclePercept);

}  // namespace cuefusion
