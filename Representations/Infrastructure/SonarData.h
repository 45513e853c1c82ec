#pragma once
#include <limits>

#include "Framework/Representation.h"

namespace cuefusion {

/// Raw chest sonar readings: nearest echo per sensor; beyond the sensor's range when nothing
/// echoed, NaN when the sensor gave nothing (a dropout).
struct SonarData {
  double left_distance_m = std::numeric_limits<double>::quiet_NaN();
  double right_distance_m = std::numeric_limits<double>::quiet_NaN();
  bool updated = false;  ///< a new measurement arrived this cycle
};

CUEFUSION_REPRESENTATION(SonarData);

}  // namespace cuefusion
