#pragma once
// What MSERSIFTDetector, DoGSIFTDetector and FernDetector share around their classifiers:
// checking the camera frame, counting degraded frames, and turning groups into the percept.

#include <opencv2/core.hpp>
#include <vector>

#include "Modules/Perception/Features/BoxCalibration.h"
#include "Modules/Perception/Features/FeatureGrouping.h"
#include "Modules/Perception/Features/ObstacleGeometry.h"
#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/FeatureObstaclePercept.h"

namespace cuefusion::features {

/// Frames a feature detector saw and why it could not use some (runtime degradation).
struct DetectorCounters {
  long frames = 0;         ///< update() calls
  long processed = 0;      ///< frames classified
  long missing_model = 0;  ///< no (or an empty) database / model loaded
  long empty_image = 0;    ///< no camera frame this cycle
  long bad_image = 0;      ///< wrong type or a size other than CameraInfo's
  long unlocated = 0;      ///< obstacle groups without distance (invalid camera matrix, ...)
  long implausible = 0;    ///< of which: the voted box's distances disagree or are too far
};

/// The grey image of a usable frame (CV_8UC3 of CameraInfo's size), else empty (counted).
cv::Mat usableGrey(const CameraImage& image, const CameraInfo& info, DetectorCounters& counters);

/// Appends every group with at least `threshold` matches that can be located; a group centred
/// inside an earlier (larger) group's full box is merged into it (score = summed matches).
void addObstacles(const std::vector<FeatureGroup>& groups, int threshold,
                  const BoxCalibration& calibration, const CameraMatrix& camera,
                  const CameraInfo& info, const LocationParameters& location,
                  FeatureObstaclePercept& out, DetectorCounters& counters);

}  // namespace cuefusion::features
