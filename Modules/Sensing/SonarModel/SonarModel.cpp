#include "Modules/Sensing/SonarModel/SonarModel.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "Framework/Error.h"
#include "Framework/Math/Pose2DMath.h"
#include "Framework/ModuleRegistry.h"
#include "Modules/Sensing/StructureEcho/StructureRays.h"

namespace cuefusion {

bool SonarModel::accept(double distance_m, int& rejected) const {
  if (std::isfinite(distance_m) && distance_m >= params.min_range_m &&
      distance_m <= params.max_range_m)
    return true;
  // NaN is a dropout; beyond max range is "no echo" on a real NAO and not counted as bad.
  if (!std::isfinite(distance_m) || distance_m < params.min_range_m) ++rejected;
  return false;
}

void SonarModel::start(const ModuleContext& /*context*/) {
  const auto bad = [](const std::string& key, double value, const char* wanted) {
    throw Error("SonarModel " + key + ": " + std::to_string(value) + " (" + wanted + ")");
  };
  if (!(params.cone_half_width_rad >= 0.0 && params.cone_half_width_rad < 1.5708))
    bad("cone_half_width_rad", params.cone_half_width_rad, "0 to pi / 2");
  const StructureEchoParameters& e = params.structure_echoes;
  const std::string echoes = "structure_echoes.";
  if (e.rays_per_cone < 1) bad(echoes + "rays_per_cone", e.rays_per_cone, "at least 1");
  if (!(e.tolerance_m >= 0.0)) bad(echoes + "tolerance_m", e.tolerance_m, "0 or more");
  if (!(e.pose_deviations >= 0.0)) bad(echoes + "pose_deviations", e.pose_deviations, "0 or more");
  if (!std::isfinite(e.mount_forward_m))
    bad(echoes + "mount_forward_m", e.mount_forward_m, "finite");
}

bool SonarModel::structureEcho(double distance_m, double axis_rad) const {
  const StructureEchoParameters& e = params.structure_echoes;
  if (!e.enabled || !pose->valid || !pose->pose.translation_m.allFinite() ||
      !std::isfinite(pose->pose.rotation_rad))
    return false;
  const Eigen::Vector2d origin = transformPoint(pose->pose, {e.mount_forward_m, 0.0});
  const double deviation = std::isfinite(pose->deviation_m) ? pose->deviation_m : 0.0;
  const double tolerance = e.tolerance_m + e.pose_deviations * deviation;
  const double structure_m =
      coneDistanceToStructure(*field, origin, pose->pose.rotation_rad + axis_rad,
                              params.cone_half_width_rad, e.rays_per_cone, params.max_range_m);
  return distance_m >= structure_m - tolerance;
}

double SonarModel::freeRange(double distance_m) const {
  // A reading is the first echo: the cone is empty up to it (but trusted only within range).
  if (!std::isfinite(distance_m) || distance_m < params.min_range_m) return 0.0;
  return std::min(distance_m, params.max_range_m);
}

void SonarModel::update(SonarObstaclePercept& out) {
  if (!sonar->updated) return;
  int rejected = 0;
  bool left = accept(sonar->left_distance_m, rejected);
  bool right = accept(sonar->right_distance_m, rejected);
  // The cone is still empty up to a structure's echo (freeRange), but the echo is no obstacle.
  int structure = 0;
  if (left && structureEcho(sonar->left_distance_m, params.left_axis_rad)) {
    left = false;
    ++structure;
  }
  if (right && structureEcho(sonar->right_distance_m, params.right_axis_rad)) {
    right = false;
    ++structure;
  }
  out.structure_echoes = structure;
  structure_echoes_total_ += structure;
  out.left_axis_rad = params.left_axis_rad;
  out.right_axis_rad = params.right_axis_rad;
  out.cone_half_width_rad = params.cone_half_width_rad;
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
