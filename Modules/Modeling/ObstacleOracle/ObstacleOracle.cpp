#include "Modules/Modeling/ObstacleOracle/ObstacleOracle.h"

#include <algorithm>
#include <cmath>

#include "Framework/Math/Pose2DMath.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void ObstacleOracle::start(const ModuleContext& context) {
  // Each robot gets its own noise stream, reproducible from the configured seed.
  std::seed_seq seq{static_cast<std::uint64_t>(params.seed),
                    static_cast<std::uint64_t>(context.robot_id)};
  rng_.seed(seq);
}

bool ObstacleOracle::reportable(const GroundTruthObstacle& o) const {
  return o.position_m.allFinite() && o.velocity_mps.allFinite() && o.distance_m <= params.range_m;
}

std::vector<ObstacleOracle::Recalled> ObstacleOracle::reported() {
  const double now = frame->time_s;
  std::vector<Recalled> out;
  if (params.memory_s <= 0.0) {
    for (const GroundTruthObstacle& o : truth->obstacles)
      if (reportable(o)) out.push_back({o, now});
    return out;
  }
  const Pose2D& robot = truth->robot_pose;
  for (const GroundTruthObstacle& o : truth->obstacles) {
    if (!reportable(o) || o.distance_m < params.camera_min_range_m ||
        std::abs(normalizeAngle(o.bearing_rad - joints->head_yaw_rad)) > params.camera_half_fov_rad)
      continue;
    const Eigen::Rotation2Dd to_field(robot.rotation_rad);
    sightings_[o.id] = {transformPoint(robot, o.position_m), to_field * o.velocity_mps, now};
  }
  for (auto it = sightings_.begin(); it != sightings_.end();) {
    const Sighting& s = it->second;
    if (now - s.time_s > params.memory_s) {
      it = sightings_.erase(it);
      continue;
    }
    GroundTruthObstacle o;
    o.id = it->first;
    o.position_m = inverseTransformPoint(robot, s.position_m + s.velocity_mps * (now - s.time_s));
    o.velocity_mps = Eigen::Rotation2Dd(-robot.rotation_rad) * s.velocity_mps;
    o.distance_m = o.position_m.norm();
    o.bearing_rad = std::atan2(o.position_m.y(), o.position_m.x());
    if (reportable(o)) out.push_back({o, s.time_s});  // it may have walked out of range
    ++it;
  }
  return out;
}

std::vector<double> ObstacleOracle::unseenDirections() {
  if (params.direction_sectors <= 0) return {};
  if (params.memory_s <= 0.0)
    return std::vector<double>(static_cast<std::size_t>(params.direction_sectors), 0.0);
  if (!directions_) directions_.emplace(params.direction_sectors);
  const double heading = truth->robot_pose.rotation_rad;
  directions_->observe(heading, joints->head_yaw_rad - params.camera_half_fov_rad,
                       joints->head_yaw_rad + params.camera_half_fov_rad, frame->time_s);
  return directions_->unseen(heading, frame->time_s, params.direction_unseen_cap_s);
}

void ObstacleOracle::update(TrackedObstacles& out) {
  out = TrackedObstacles{};
  if (!truth->valid) {
    ++invalid_truth_cycles_;
    return;
  }
  for (const GroundTruthObstacle& o : truth->obstacles)
    if (!o.position_m.allFinite() || !o.velocity_mps.allFinite()) ++out.dropped_measurements;
  dropped_total_ += out.dropped_measurements;
  out.dropped_total = dropped_total_;
  std::normal_distribution<double> unit_noise(0.0, 1.0);
  const double position_std = std::max(params.position_noise_m, params.min_reported_position_std_m);
  const double velocity_std =
      std::max(params.velocity_noise_mps, params.min_reported_velocity_std_mps);
  for (const auto& [o, seen_s] : reported()) {
    // Draw all four every time so the stream does not depend on which noise is zero.
    const Eigen::Vector2d position_error(unit_noise(rng_), unit_noise(rng_));
    const Eigen::Vector2d velocity_error(unit_noise(rng_), unit_noise(rng_));
    TrackedObstacle t;
    t.id = o.id;
    t.position_m = o.position_m + params.position_noise_m * position_error;
    t.velocity_mps = o.velocity_mps + params.velocity_noise_mps * velocity_error;
    t.position_covariance = Eigen::Matrix2d::Identity() * position_std * position_std;
    t.velocity_covariance = Eigen::Matrix2d::Identity() * velocity_std * velocity_std;
    t.distance_m = t.position_m.norm();
    t.bearing_rad = std::atan2(t.position_m.y(), t.position_m.x());
    t.distance_std_m = position_std;
    t.bearing_std_rad = position_std / std::max(t.distance_m, 1e-3);
    t.last_seen_s = seen_s;
    t.updates = 1000;  // a perfect track counts as long established
    t.confirmed = true;
    out.obstacles.push_back(t);
  }
  out.direction_unseen_s = unseenDirections();
}

CUEFUSION_MODULE(ObstacleOracle, "Modeling")

}  // namespace cuefusion
