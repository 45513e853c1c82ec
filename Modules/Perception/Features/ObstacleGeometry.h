#pragma once
#include <optional>

#include "Modules/Perception/Features/BoxCalibration.h"
#include "Modules/Perception/Features/FeatureGrouping.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/ImageObstacle.h"

namespace cuefusion::features {

/// The percept entry of an obstacle group: the calibrated full box (clipped to the image),
/// distance from the known obstacle height against the box height, bearing of the box
/// centre, score = obstacle matches. Nothing if the camera matrix is invalid or the box
/// degenerate.
std::optional<ImageObstacle> locateObstacle(const FeatureGroup& group,
                                            const BoxCalibration& calibration,
                                            const CameraMatrix& camera, const CameraInfo& info,
                                            double obstacle_height_m);

}  // namespace cuefusion::features
