#pragma once
#include "Framework/Representation.h"
#include "Representations/Pose2D.h"

namespace cuefusion {

/// The robot's pose on the field (field frame: origin at the centre, x towards the
/// opponent goal).
struct RobotPose {
  Pose2D pose;
  double deviation_m = 0.0;  ///< expected position error
  bool valid = false;
};

CUEFUSION_REPRESENTATION(RobotPose);

}  // namespace cuefusion
