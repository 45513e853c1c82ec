#pragma once
#include "Framework/Representation.h"

namespace cuefusion {

/// Body velocity command for the walking engine, in robot coordinates.
struct WalkRequest {
  double vx_mps = 0.0;       ///< forward
  double vy_mps = 0.0;       ///< left
  double omega_radps = 0.0;  ///< counter-clockwise
};

CUEFUSION_REPRESENTATION(WalkRequest);

}  // namespace cuefusion
