#include "Modules/Perception/Features/ObstacleGeometry.h"

#include <algorithm>
#include <cmath>

#include "Framework/Math/CameraGeometry.h"

namespace cuefusion::features {

std::optional<ImageObstacle> locateObstacle(const FeatureGroup& group,
                                            const BoxCalibration& calibration,
                                            const CameraMatrix& camera, const CameraInfo& info,
                                            const LocationParameters& parameters,
                                            LocationFailure* failure) {
  auto fail = [failure](LocationFailure why) -> std::optional<ImageObstacle> {
    if (failure) *failure = why;
    return std::nullopt;
  };
  if (failure) *failure = LocationFailure::none;
  if (!camera.valid) return fail(LocationFailure::no_camera);
  const bool voted = group.votes > 0 && group.voted_box.height > 0.0;
  if (!voted && parameters.require_votes) return fail(LocationFailure::implausible);
  const cv::Rect2d full = voted ? group.voted_box : calibration.apply(group.box);
  if (!(full.height > 0.5) || !(full.width > 0.0)) return fail(LocationFailure::degenerate);
  const double u = full.x + 0.5 * full.width;
  const double bottom = full.y + full.height;
  const auto from_height = distanceFromHeight(camera.camera_to_robot, info, u, full.y, bottom,
                                              parameters.obstacle_height_m);
  if (!from_height || !std::isfinite(*from_height)) return fail(LocationFailure::degenerate);
  double distance = *from_height;
  if (voted) {
    // The feet: the ray through the bottom centre meets the ground (a virtual pixel below the
    // image is fine: the ray is still defined). Above the horizon it does not: implausible.
    const auto feet = imageToPlane(camera.camera_to_robot, info, {u, bottom}, 0.0);
    if (!feet) return fail(LocationFailure::implausible);
    const double from_ground = feet->head(2).norm();
    if (!(from_ground > 0.0) ||
        std::max(from_ground, distance) >
            parameters.max_distance_disagreement * std::min(from_ground, distance))
      return fail(LocationFailure::implausible);
    distance = std::sqrt(from_ground * distance);
  }
  if (!(distance <= parameters.max_distance_m)) return fail(LocationFailure::implausible);
  ImageObstacle obstacle;
  const double x0 = std::clamp(full.x, 0.0, static_cast<double>(info.width_px));
  const double y0 = std::clamp(full.y, 0.0, static_cast<double>(info.height_px));
  const double x1 = std::clamp(full.x + full.width, 0.0, static_cast<double>(info.width_px));
  const double y1 = std::clamp(bottom, 0.0, static_cast<double>(info.height_px));
  obstacle.x_px = static_cast<int>(std::lround(x0));
  obstacle.y_px = static_cast<int>(std::lround(y0));
  obstacle.width_px = static_cast<int>(std::lround(x1 - x0));
  obstacle.height_px = static_cast<int>(std::lround(y1 - y0));
  obstacle.distance_m = distance;
  obstacle.bearing_rad =
      bearingAtDistance(camera.camera_to_robot, info, {u, full.y + 0.5 * full.height}, distance);
  obstacle.score = group.matches();
  return obstacle;
}

LocationParameters decisionLocation(const MatchRule& rule, LocationParameters location) {
  if (rule.max_distance_disagreement > 0.0) {
    location.max_distance_disagreement =
        std::min(location.max_distance_disagreement, rule.max_distance_disagreement);
    location.require_votes = true;
  }
  return location;
}

bool plausibleGroup(const FeatureGroup& group, const MatchRule& rule, const CameraMatrix& camera,
                    const CameraInfo& info) {
  if (!(rule.max_distance_disagreement > 0.0)) return true;
  LocationParameters location;
  location.max_distance_disagreement = rule.max_distance_disagreement;
  location.require_votes = true;
  return locateObstacle(group, BoxCalibration{}, camera, info, location).has_value();
}

}  // namespace cuefusion::features
