#include "Behavior/Options/HeadScan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion {

HeadScan::HeadScan(const BehaviorWorld& world, const HeadScanParameters& parameters)
    : StateOption("HeadScan", {"sweep", "look_at_obstacle", "glance", "survey"}),
      world_(world),
      params_(parameters) {}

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

const TrackedObstacle* HeadScan::threat() const {
  if (params_.threat_horizon_s <= 0.0) return nullptr;
  const TrackedObstacle* nearest = nullptr;
  for (const auto& o : world_.obstacles->obstacles) {
    if (!o.confirmed || !o.position_m.allFinite() || !o.velocity_mps.allFinite()) continue;
    const double distance = o.position_m.norm();
    if (distance > params_.near_obstacle_m) continue;
    // Closest approach of its own motion to the robot's centre: the head needs to know who
    // comes, whatever the robot does (that is the walker's business).
    const Eigen::Vector2d& v = o.velocity_mps;
    const double t = v.squaredNorm() > 1e-12 ? std::clamp(-o.position_m.dot(v) / v.squaredNorm(),
                                                          0.0, params_.threat_horizon_s)
                                             : 0.0;
    if ((o.position_m + v * t).norm() >= params_.threat_distance_m) continue;
    if (nearest == nullptr || distance < nearest->position_m.norm()) nearest = &o;
  }
  return nearest;
}

const TrackedObstacle* HeadScan::target() {
  const double now = world_.frame->time_s;
  if (const TrackedObstacle* coming = threat()) {
    // Only a target younger than min_target_s delays the switch (no head flicker).
    const bool hold = target_id_ != coming->id && now - target_since_s_ < params_.min_target_s;
    if (!hold) {
      if (coming->id != target_id_) {
        target_id_ = coming->id;
        target_since_s_ = now;
      }
      return coming;
    }
  }
  const TrackedObstacle* kept = nullptr;
  for (const auto& o : world_.obstacles->obstacles)
    if (o.id == target_id_ && o.position_m.allFinite() &&
        o.position_m.norm() <= params_.release_obstacle_m)
      kept = &o;
  const TrackedObstacle* stalest = stalestNearTrack();
  const TrackedObstacle* chosen = nullptr;
  if (kept != nullptr && now - target_since_s_ < params_.min_target_s)
    chosen = kept;
  else if (stalest != nullptr)
    chosen = stalest;
  else
    chosen = nearestObstacle();
  if (chosen != nullptr && chosen->id != target_id_) {
    target_id_ = chosen->id;
    target_since_s_ = now;
  }
  return chosen;
}

const TrackedObstacle* HeadScan::stalestNearTrack() const {
  const double now = world_.frame->time_s;
  const double reach = std::min(params_.near_obstacle_m, params_.release_obstacle_m);
  const TrackedObstacle* stalest = nullptr;
  double stalest_score = 0.0;
  for (const auto& o : world_.obstacles->obstacles) {
    if (!o.position_m.allFinite()) continue;
    const double distance = o.position_m.norm();
    const double unseen = now - o.last_seen_s;
    if (distance > reach || unseen < params_.refresh_after_s) continue;
    const double score = unseen / std::max(distance, 0.3);
    if (stalest == nullptr || score > stalest_score) {
      stalest = &o;
      stalest_score = score;
    }
  }
  return stalest;
}

double HeadScan::glanceDuration() const {
  return params_.glance_yaw_rad / std::max(params_.speed_radps, 0.1) + params_.glance_hold_s;
}

bool HeadScan::surveying() const {
  return params_.survey_amplitude_rad > 0.0 &&
         world_.motion->mode != MotionRequest::Mode::walk_to_target;
}

bool HeadScan::obstacleNeedsLook(double distance_m) const {
  if (!surveying()) return distance_m < params_.near_obstacle_m;
  return threat() != nullptr || stalestNearTrack() != nullptr;
}

std::optional<HeadScanState> HeadScan::next() {
  const TrackedObstacle* nearest = nearestObstacle();
  const double distance = nearest != nullptr ? nearest->position_m.norm() : 1e9;
  const double now = world_.frame->time_s;
  const bool crowded =
      params_.crowded_glance_interval_s > 0.0 && distance < params_.crowded_distance_m;
  const double interval = crowded ? params_.crowded_glance_interval_s : params_.glance_interval_s;
  const bool glance_due = interval > 0.0 && now - last_glance_s_ >= interval;
  // The survey covers the sides itself: no glances while standing.
  const bool surveying_now = surveying();
  const HeadScanState scan = surveying_now ? HeadScanState::survey : HeadScanState::sweep;
  switch (state()) {
    case HeadScanState::sweep:
    case HeadScanState::survey:
      if (state() != scan) return scan;
      if (glance_due && !surveying_now) return HeadScanState::glance;
      if (obstacleNeedsLook(distance)) return HeadScanState::look_at_obstacle;
      return std::nullopt;
    case HeadScanState::look_at_obstacle:
      if (stateTime() < params_.min_look_s) return std::nullopt;
      if (glance_due && !surveying_now) return HeadScanState::glance;
      if (surveying_now ? !obstacleNeedsLook(distance) : distance > params_.release_obstacle_m)
        return scan;
      return std::nullopt;
    case HeadScanState::glance:
      if (stateTime() < glanceDuration()) return std::nullopt;
      last_glance_s_ = now;
      glance_side_ = -glance_side_;
      return obstacleNeedsLook(distance) ? HeadScanState::look_at_obstacle : scan;
  }
  return std::nullopt;
}

void HeadScan::action(OptionCycle& /*cycle*/) {
  HeadRequest& head = *world_.head;
  head.pitch_rad = params_.pitch_rad;
  head.speed_radps = params_.speed_radps;
  const double walking = std::clamp(walkingDirection(), -params_.max_yaw_rad, params_.max_yaw_rad);
  double yaw = walking;
  if (state() == HeadScanState::glance) {
    head.yaw_rad = std::clamp(glance_side_ * params_.glance_yaw_rad, -params_.look_max_yaw_rad,
                              params_.look_max_yaw_rad);
    return;
  }
  const TrackedObstacle* nearest = state() == HeadScanState::look_at_obstacle ? target() : nullptr;
  if (state() == HeadScanState::look_at_obstacle && nearest != nullptr) {
    const double bearing = std::atan2(nearest->position_m.y(), nearest->position_m.x());
    // Its side towards the path, so both stay in the image.
    const double towards_path = normalizeAngle(walking - bearing);
    yaw = bearing + std::clamp(towards_path, -params_.side_offset_rad, params_.side_offset_rad);
    head.yaw_rad = std::clamp(yaw, -params_.look_max_yaw_rad, params_.look_max_yaw_rad);
    return;
  }
  if (state() == HeadScanState::survey) {
    const double phase =
        2.0 * std::numbers::pi * stateTime() / std::max(params_.survey_period_s, 0.1);
    head.yaw_rad = std::clamp(params_.survey_amplitude_rad * std::sin(phase),
                              -params_.look_max_yaw_rad, params_.look_max_yaw_rad);
    return;
  }
  const double phase = 2.0 * std::numbers::pi * stateTime() / std::max(params_.sweep_period_s, 0.1);
  yaw = walking + params_.sweep_amplitude_rad * std::sin(phase);
  head.yaw_rad = std::clamp(yaw, -params_.max_yaw_rad, params_.max_yaw_rad);
}

}  // namespace cuefusion
