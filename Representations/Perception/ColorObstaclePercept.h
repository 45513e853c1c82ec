#pragma once
#include <vector>

#include "Framework/Representation.h"
#include "Representations/Perception/ImageObstacle.h"

namespace cuefusion {

/// Scheme VC: robots found from their red or blue colour patterns.
struct ColorObstaclePercept {
  std::vector<ImageObstacle> obstacles;
  bool image_processed = false;  ///< false when no usable image arrived (degraded output)
};

CUEFUSION_REPRESENTATION(ColorObstaclePercept);

}  // namespace cuefusion
