#include "Modules/Perception/Features/DetectorFactory.h"

namespace cuefusion::features {

void runDetector(FeatureObstacleDetector* detector, const CameraImage& image,
                 const CameraInfo& info, const CameraMatrix& camera, int threshold_override,
                 const LocationParameters& location, FeatureObstaclePercept& out,
                 DetectorCounters& counters) {
  ++counters.frames;
  if (!detector || detector->database().empty()) {
    ++counters.missing_model;
    return;
  }
  const cv::Mat grey = usableGrey(image, info, counters);
  if (grey.empty()) return;
  const FeatureDetection detection = detector->detect(grey, threshold_override);
  ++counters.processed;
  out.image_processed = true;
  out.features = detection.features.size();
  out.obstacle_matches = detection.obstacleMatches();
  // The learned decision's geometric check (if any) holds in the module too.
  addObstacles(detection.groups, detection.threshold, detector->database().calibration, camera,
               info, decisionLocation(detector->database().rule, location), out, counters);
}

}  // namespace cuefusion::features
