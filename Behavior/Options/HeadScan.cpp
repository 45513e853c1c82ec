#include "Behavior/Options/HeadScan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion {

HeadScan::HeadScan(const BehaviorWorld& world, const HeadScanParameters& parameters)
    : StateOption("HeadScan", {"sweep", "look_at_obstacle"}), world_(world), params_(parameters) {}

double HeadScan::walkingDirection() const {
  const MotionRequest& motion = *world_.motion;
  if (motion.mode != MotionRequest::Mode::walk_to_target || !world_.pose->valid) return 0.0;
  const Eigen::Vector2d target =
      inverseTransformPoint(world_.pose->pose, motion.target_field.translation_m);
  if (!target.allFinite() || target.norm() < 1e-6) return 0.0;
  return std::atan2(target.y(), target.x());
}

const TrackedObstacle* HeadScan::nearestObstacle() const {
  const TrackedObstacle* nearest = nullptr;
  for (const auto& o : world_.obstacles->obstacles) {
    if (!o.position_m.allFinite()) continue;
    if (nearest == nullptr || o.position_m.norm() < nearest->position_m.norm()) nearest = &o;
  }
  return nearest;
}

std::optional<HeadScanState> HeadScan::next() {
  const TrackedObstacle* nearest = nearestObstacle();
  const double distance = nearest != nullptr ? nearest->position_m.norm() : 1e9;
  switch (state()) {
    case HeadScanState::sweep:
      if (distance < params_.near_obstacle_m) return HeadScanState::look_at_obstacle;
      return std::nullopt;
    case HeadScanState::look_at_obstacle:
      if (distance > params_.release_obstacle_m && stateTime() >= params_.min_look_s)
        return HeadScanState::sweep;
      return std::nullopt;
  }
  return std::nullopt;
}

void HeadScan::action(OptionCycle& /*cycle*/) {
  HeadRequest& head = *world_.head;
  head.pitch_rad = params_.pitch_rad;
  head.speed_radps = params_.speed_radps;
  const double walking = std::clamp(walkingDirection(), -params_.max_yaw_rad, params_.max_yaw_rad);
  double yaw = walking;
  const TrackedObstacle* nearest = nearestObstacle();
  if (state() == HeadScanState::look_at_obstacle && nearest != nullptr) {
    const double bearing = std::atan2(nearest->position_m.y(), nearest->position_m.x());
    // Its side towards the path, so both stay in the image.
    const double towards_path = normalizeAngle(walking - bearing);
    yaw = bearing + std::clamp(towards_path, -params_.side_offset_rad, params_.side_offset_rad);
    head.yaw_rad = std::clamp(yaw, -params_.look_max_yaw_rad, params_.look_max_yaw_rad);
    return;
  } else {
    const double phase =
        2.0 * std::numbers::pi * stateTime() / std::max(params_.sweep_period_s, 0.1);
    yaw = walking + params_.sweep_amplitude_rad * std::sin(phase);
  }
  head.yaw_rad = std::clamp(yaw, -params_.max_yaw_rad, params_.max_yaw_rad);
}

}  // namespace cuefusion
