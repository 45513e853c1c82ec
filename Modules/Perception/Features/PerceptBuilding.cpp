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
                  const CameraInfo& info, const LocationParameters& location,
                  FeatureObstaclePercept& out, DetectorCounters& counters) {
  const std::size_t first = out.obstacles.size();
  for (const FeatureGroup& group : groups) {  // largest first
    if (group.matches() < threshold) continue;
    LocationFailure failure = LocationFailure::none;
    const auto obstacle = locateObstacle(group, calibration, camera, info, location, &failure);
    if (!obstacle) {
      ++counters.unlocated;
      if (failure == LocationFailure::implausible) ++counters.implausible;
      continue;
    }
    // A smaller group centred inside a larger one's full box is another part of the same
    // obstacle: its matches count for that one.
    const double cx = obstacle->x_px + 0.5 * obstacle->width_px;
    const double cy = obstacle->y_px + 0.5 * obstacle->height_px;
    bool merged = false;
    for (std::size_t i = first; i < out.obstacles.size() && !merged; ++i) {
      ImageObstacle& kept = out.obstacles[i];
      if (cx >= kept.x_px && cx < kept.x_px + kept.width_px && cy >= kept.y_px &&
          cy < kept.y_px + kept.height_px) {
        kept.score += obstacle->score;
        merged = true;
      }
    }
    if (!merged) out.obstacles.push_back(*obstacle);
  }
}

}  // namespace cuefusion::features
