#include "Modules/Perception/Features/ObstacleGeometry.h"

#include <algorithm>
#include <cmath>

#include "Framework/Math/CameraGeometry.h"

namespace cuefusion::features {

std::optional<ImageObstacle> locateObstacle(const FeatureGroup& group,
                                            const BoxCalibration& calibration,
                                            const CameraMatrix& camera, const CameraInfo& info,
                                            double obstacle_height_m) {
  if (!camera.valid) return std::nullopt;
  const cv::Rect2d full = calibration.apply(group.box);
  if (!(full.height > 0.5) || !(full.width > 0.0)) return std::nullopt;
  const double u = full.x + 0.5 * full.width;
  const auto distance = distanceFromHeight(camera.camera_to_robot, info, u, full.y,
                                           full.y + full.height, obstacle_height_m);
  if (!distance || !std::isfinite(*distance)) return std::nullopt;
  ImageObstacle obstacle;
  const double x0 = std::clamp(full.x, 0.0, static_cast<double>(info.width_px));
  const double y0 = std::clamp(full.y, 0.0, static_cast<double>(info.height_px));
  const double x1 = std::clamp(full.x + full.width, 0.0, static_cast<double>(info.width_px));
  const double y1 = std::clamp(full.y + full.height, 0.0, static_cast<double>(info.height_px));
  obstacle.x_px = static_cast<int>(std::lround(x0));
  obstacle.y_px = static_cast<int>(std::lround(y0));
  obstacle.width_px = static_cast<int>(std::lround(x1 - x0));
  obstacle.height_px = static_cast<int>(std::lround(y1 - y0));
  obstacle.distance_m = *distance;
  obstacle.bearing_rad =
      bearingOfPixel(camera.camera_to_robot, info, {u, full.y + 0.5 * full.height});
  obstacle.score = group.matches();
  return obstacle;
}

}  // namespace cuefusion::features
