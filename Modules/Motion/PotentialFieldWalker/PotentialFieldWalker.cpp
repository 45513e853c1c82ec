#include "Modules/Motion/PotentialFieldWalker/PotentialFieldWalker.h"

#include "Framework/Math/Pose2DMath.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void PotentialFieldWalker::update(WalkRequest& out) {
  out = WalkRequest{};
  last_step_ = NavigationStep{};
  field_obstacles_.clear();
  for (const auto& o : obstacles->obstacles)
    field_obstacles_.push_back({o.id, o.position_m, o.velocity_mps, o.position_covariance,
                                o.velocity_covariance, o.updates});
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
