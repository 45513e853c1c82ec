// A diagnostic reference for experiment h2: VM's percept as a perfect outlier rejector would
// leave it, so the tracker's error on it bounds what any fix of false or gross detections
// (phantom tracks) can gain.
#pragma once

#include "Representations/Perception/FeatureObstaclePercept.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion::app {

/// The percept with only the detection nearest in bearing to `truth`, and only if its distance
/// is within max_relative_error of the true distance; none without a truth. The frame's counts
/// are kept (the camera looked: tracks in view were missed).
FeatureObstaclePercept cleanedByTruth(const FeatureObstaclePercept& percept,
                                      const GroundTruthObstacle* truth, double max_relative_error);

}  // namespace cuefusion::app
