#include "Modules/Perception/Features/PerceptBuilding.h"

#include "Modules/Perception/Features/FeatureObstacleDetector.h"
#include "Modules/Perception/Features/ObstacleGeometry.h"

namespace cuefusion::features {

cv::Mat usableGrey(const CameraImage& image, const CameraInfo& info, DetectorCounters& counters) {
  if (image.bgr.empty()) {
    ++counters.empty_image;
    return {};
  }
  if (image.bgr.type() != CV_8UC3 || image.bgr.cols != info.width_px ||
      image.bgr.rows != info.height_px) {
    ++counters.bad_image;
    return {};
  }
  return toGrey(image.bgr);
}

void addObstacles(const std::vector<FeatureGroup>& groups, int threshold,
                  const BoxCalibration& calibration, const CameraMatrix& camera,
                  const CameraInfo& info, double obstacle_height_m, FeatureObstaclePercept& out,
                  DetectorCounters& counters) {
  for (const FeatureGroup& group : groups) {
    if (group.matches() < threshold) continue;
    const auto obstacle = locateObstacle(group, calibration, camera, info, obstacle_height_m);
    if (obstacle)
      out.obstacles.push_back(*obstacle);
    else
      ++counters.unlocated;
  }
}

}  // namespace cuefusion::features
