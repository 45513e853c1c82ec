#include "Behavior/Options/SafeNavigateTo.h"

#include <algorithm>
#include <cmath>

namespace cuefusion {

SafeNavigateTo::SafeNavigateTo(const BehaviorWorld& world,
                               const SafeNavigateToParameters& parameters)
    : StateOption("SafeNavigateTo", {"wait_for_pose", "walk", "finished"}),
      world_(world),
      params_(parameters) {}

double SafeNavigateTo::distanceToWaypoint() const {
  if (index_ >= params_.waypoints.size()) return 0.0;
  const Waypoint& w = params_.waypoints[index_];
  return (Eigen::Vector2d(w.x_m, w.y_m) - world_.pose->pose.translation_m).norm();
}

std::optional<SafeNavigateToState> SafeNavigateTo::next() {
  using S = SafeNavigateToState;
  const bool pose_ok = world_.pose->valid;
  switch (state()) {
    case S::wait_for_pose:
      if (params_.waypoints.empty()) return S::finished;
      if (pose_ok) return S::walk;
      return std::nullopt;
    case S::walk:
      if (!pose_ok) return S::wait_for_pose;
      if (distanceToWaypoint() > params_.arrival_tolerance_m) return std::nullopt;
      if (index_ + 1 >= params_.waypoints.size()) return S::finished;
      ++index_;
      return S::walk;  // re-entered: the state time restarts for the next waypoint
    case S::finished:
      // index_ still names the last waypoint (none: distance 0): walk back to it when moved
      // too far away.
      if (params_.return_distance_m > 0.0 && pose_ok &&
          distanceToWaypoint() > std::max(params_.return_distance_m, params_.arrival_tolerance_m))
        return S::walk;
      return std::nullopt;
  }
  return std::nullopt;
}

void SafeNavigateTo::action(OptionCycle& /*cycle*/) {
  MotionRequest& motion = *world_.motion;
  BehaviorStatus& status = *world_.status;
  status.waypoint_count = static_cast<int>(params_.waypoints.size());
  status.waypoint_index = static_cast<int>(index_);
  status.finished = state() == SafeNavigateToState::finished;
  status.distance_to_waypoint_m = world_.pose->valid ? distanceToWaypoint() : 0.0;
  if (state() != SafeNavigateToState::walk) {
    motion = MotionRequest{};  // stand
    return;
  }
  const Waypoint& w = params_.waypoints[index_];
  const Eigen::Vector2d target(w.x_m, w.y_m);
  const Eigen::Vector2d towards = target - world_.pose->pose.translation_m;
  motion.mode = MotionRequest::Mode::walk_to_target;
  motion.target_field.translation_m = target;
  motion.target_field.rotation_rad = std::atan2(towards.y(), towards.x());
  motion.speed_fraction = params_.speed_fraction;
}

}  // namespace cuefusion
