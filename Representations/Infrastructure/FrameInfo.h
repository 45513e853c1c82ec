#pragma once
#include <cstdint>

#include "Framework/Representation.h"

namespace cuefusion {

/// The cycle's clock: the only time modules may read.
struct FrameInfo {
  std::int64_t cycle = 0;            ///< cycle number, 0 for the first
  double time_s = 0.0;               ///< time of this cycle's sensor data
  double cycle_time_s = 1.0 / 30.0;  ///< nominal period of the cognition cycle
};

CUEFUSION_REPRESENTATION(FrameInfo);

}  // namespace cuefusion
