#pragma once
#include "Framework/Representation.h"
#include "Representations/Pose2D.h"

namespace cuefusion {

/// Accumulated odometry of the walk since start-up (drifts; differences are what matter).
struct OdometryData {
  Pose2D pose;
};

CUEFUSION_REPRESENTATION(OdometryData);

}  // namespace cuefusion
