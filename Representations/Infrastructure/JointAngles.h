#pragma once
#include "Framework/Representation.h"

namespace cuefusion {

/// Measured head joint angles (the joints that move the camera).
struct JointAngles {
  double head_yaw_rad = 0.0;    ///< positive turns the head left
  double head_pitch_rad = 0.0;  ///< positive tilts the head down
};

CUEFUSION_REPRESENTATION(JointAngles);

}  // namespace cuefusion
