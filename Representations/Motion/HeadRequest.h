#pragma once
#include "Framework/Representation.h"

namespace cuefusion {

/// Target head joint angles.
struct HeadRequest {
  double yaw_rad = 0.0;
  double pitch_rad = 0.35;  ///< looking slightly down at the field
  double speed_radps = 2.0;
};

CUEFUSION_REPRESENTATION(HeadRequest);

}  // namespace cuefusion
