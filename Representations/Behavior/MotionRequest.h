#pragma once
#include "Framework/Representation.h"
#include "Representations/Pose2D.h"

namespace cuefusion {

/// What behaviour wants the body to do; the walker turns it into a WalkRequest.
struct MotionRequest {
  enum class Mode { stand, walk_to_target };
  Mode mode = Mode::stand;
  Pose2D target_field;          ///< target in field coordinates (walk_to_target)
  double speed_fraction = 1.0;  ///< of the walk limits
};

CUEFUSION_REPRESENTATION(MotionRequest);

}  // namespace cuefusion
