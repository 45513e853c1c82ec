#pragma once
#include <vector>

#include "Framework/Representation.h"
#include "Representations/Perception/ImageObstacle.h"

namespace cuefusion {

/// Scheme VM (and its baselines): obstacles found from local features matched against the
/// learned obstacle and background databases; score = obstacle matches in the region.
struct FeatureObstaclePercept {
  std::vector<ImageObstacle> obstacles;
  int features = 0;              ///< descriptors computed this frame
  int obstacle_matches = 0;      ///< of which matched the obstacle database
  bool image_processed = false;  ///< false when no usable image arrived (degraded output)
};

CUEFUSION_REPRESENTATION(FeatureObstaclePercept);

}  // namespace cuefusion
