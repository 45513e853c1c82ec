#include "Modules/Motion/PotentialFieldWalker/PotentialFieldWalker.h"

#include <cmath>

#include "Framework/Math/Pose2DMath.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void PotentialFieldWalker::addBoundary() {
  if (!pose->valid || !pose->pose.translation_m.allFinite() ||
      !std::isfinite(pose->pose.rotation_rad))
    return;
  const Eigen::Vector2d p = pose->pose.translation_m;
  const double r = params.obstacle_radius_m;
  int id = -1;
  for (int axis = 0; axis < 2; ++axis) {
    const double half = axis == 0 ? params.boundary_half_x_m : params.boundary_half_y_m;
    if (half <= 0.0) {
      id -= 2;
      continue;
    }
    for (double sign : {1.0, -1.0}) {
      const double gap = half - sign * p[axis];  // robot centre to the edge
      if (gap < params.boundary_influence_m) {
        Eigen::Vector2d point = p;
        point[axis] = sign * (half + r);  // a still obstacle just beyond the edge
        FieldObstacle o;
        o.id = id;
        o.position_m = inverseTransformPoint(pose->pose, point);
        field_obstacles_.push_back(o);
      }
      --id;
    }
  }
}

void PotentialFieldWalker::update(WalkRequest& out) {
  out = WalkRequest{};
  last_step_ = NavigationStep{};
  field_obstacles_.clear();
  for (const auto& o : obstacles->obstacles)
    field_obstacles_.push_back({o.id, o.position_m, o.velocity_mps, o.position_covariance,
                                o.velocity_covariance, o.updates});
  addBoundary();
  if (motion->mode != MotionRequest::Mode::walk_to_target) {
    // Standing is not an excuse to be walked into: back off from what comes too close.
    navigator_.resetProgress();
    last_step_ = navigator_.stand(params, field_obstacles_);
    out = {last_step_.command.vx_mps, last_step_.command.vy_mps, last_step_.command.omega_radps};
    return;
  }
  const Pose2D& target = motion->target_field;
  if (!pose->valid || !pose->pose.translation_m.allFinite() ||
      !std::isfinite(pose->pose.rotation_rad) || !target.translation_m.allFinite()) {
    ++invalid_input_cycles_;
    navigator_.resetProgress();
    return;
  }
  const Eigen::Vector2d target_robot = inverseTransformPoint(pose->pose, target.translation_m);
  last_step_ = navigator_.step(params, frame->time_s, target_robot, motion->speed_fraction,
                               field_obstacles_, pose->pose.rotation_rad);
  out.vx_mps = last_step_.command.vx_mps;
  out.vy_mps = last_step_.command.vy_mps;
  out.omega_radps = last_step_.command.omega_radps;
}

CUEFUSION_MODULE(PotentialFieldWalker, "Motion")

}  // namespace cuefusion
