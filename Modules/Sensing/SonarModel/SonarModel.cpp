#include "Modules/Sensing/SonarModel/SonarModel.h"

#include <algorithm>
#include <cmath>

#include "Framework/ModuleRegistry.h"

namespace cuefusion {

bool SonarModel::accept(double distance_m, int& rejected) const {
  if (std::isfinite(distance_m) && distance_m >= params.min_range_m &&
      distance_m <= params.max_range_m)
    return true;
  // NaN is a dropout; beyond max range is "no echo" on a real NAO and not counted as bad.
  if (!std::isfinite(distance_m) || distance_m < params.min_range_m) ++rejected;
  return false;
}

double SonarModel::freeRange(double distance_m) const {
  // A reading is the first echo: the cone is empty up to it (but trusted only within range).
  if (!std::isfinite(distance_m) || distance_m < params.min_range_m) return 0.0;
  return std::min(distance_m, params.max_range_m);
}

void SonarModel::update(SonarObstaclePercept& out) {
  if (!sonar->updated) return;
  int rejected = 0;
  const bool left = accept(sonar->left_distance_m, rejected);
  const bool right = accept(sonar->right_distance_m, rejected);
  out.left_axis_rad = params.left_axis_rad;
  out.right_axis_rad = params.right_axis_rad;
  out.left_free_m = freeRange(sonar->left_distance_m);
  out.right_free_m = freeRange(sonar->right_distance_m);
  out.rejected_readings = rejected;
  rejected_total_ += rejected;
  if (!left && !right) return;
  out.valid = true;
  if (left && right &&
      std::abs(sonar->left_distance_m - sonar->right_distance_m) <= params.both_tolerance_m) {
    out.side = SonarObstaclePercept::Side::both;
    out.distance_m = std::min(sonar->left_distance_m, sonar->right_distance_m);
    out.bearing_rad = 0.5 * (params.left_axis_rad + params.right_axis_rad);
  } else if (left && (!right || sonar->left_distance_m < sonar->right_distance_m)) {
    out.side = SonarObstaclePercept::Side::left;
    out.distance_m = sonar->left_distance_m;
    out.bearing_rad = params.left_axis_rad;
  } else {
    out.side = SonarObstaclePercept::Side::right;
    out.distance_m = sonar->right_distance_m;
    out.bearing_rad = params.right_axis_rad;
  }
  out.distance_is_upper_bound =
      out.distance_m <= params.min_range_m + params.blind_edge_tolerance_m;
}

CUEFUSION_MODULE(SonarModel, "Sensing")

}  // namespace cuefusion
