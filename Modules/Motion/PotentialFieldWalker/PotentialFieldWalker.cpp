#include "Modules/Motion/PotentialFieldWalker/PotentialFieldWalker.h"

#include <algorithm>
#include <cmath>

#include "Framework/Math/Pose2DMath.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void PotentialFieldWalker::addBoundary() {
  if (!pose->valid || !pose->pose.translation_m.allFinite() ||
      !std::isfinite(pose->pose.rotation_rad))
    return;
  int id = -1;
  for (int axis = 0; axis < 2; ++axis) {
    const double half = axis == 0 ? field->barrier_half_x_m : field->barrier_half_y_m;
    for (double sign : {1.0, -1.0}) {
      // The edge's point nearest the robot.
      Eigen::Vector2d edge = pose->pose.translation_m;
      edge[axis] = sign * half;
      if (half > 0.0) addStillSurface(id, edge);
      --id;
    }
  }
}

void PotentialFieldWalker::addStillSurface(int id, const Eigen::Vector2d& surface) {
  const Eigen::Vector2d robot = pose->pose.translation_m;
  const Eigen::Vector2d away = surface - robot;
  const double distance = away.norm();
  if (distance >= params.boundary_influence_m) return;
  // Inside a post or on a net the direction is undefined: push along +x of the robot.
  const Eigen::Vector2d direction =
      distance > 1e-6
          ? Eigen::Vector2d(away / distance)
          : Eigen::Vector2d(Eigen::Rotation2Dd(pose->pose.rotation_rad) * Eigen::Vector2d::UnitX());
  FieldObstacle o;
  o.id = id;
  o.position_m = inverseTransformPoint(pose->pose, surface + direction * params.obstacle_radius_m);
  field_obstacles_.push_back(o);
}

void PotentialFieldWalker::addGoals() {
  if (field->goal_line_half_x_m <= 0.0 || !pose->valid || !pose->pose.translation_m.allFinite() ||
      !std::isfinite(pose->pose.rotation_rad))
    return;
  const Eigen::Vector2d robot = pose->pose.translation_m;
  const double gx = field->goal_line_half_x_m;
  const double gy = field->goal_half_width_m;
  int id = -5;
  for (double side : {1.0, -1.0}) {
    for (double y : {gy, -gy}) {
      const Eigen::Vector2d post(side * gx, y);
      const Eigen::Vector2d towards_robot = robot - post;
      const double distance = towards_robot.norm();
      const Eigen::Vector2d surface =
          distance > field->goal_post_radius_m
              ? Eigen::Vector2d(post + towards_robot / distance * field->goal_post_radius_m)
              : robot;
      addStillSurface(id--, surface);
    }
    // The net: its two sides and back, behind the goal line (posts to the back corners).
    const double back = side * (gx + field->goal_depth_m);
    const Eigen::Vector2d corners[4] = {{side * gx, gy}, {back, gy}, {back, -gy}, {side * gx, -gy}};
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d a = corners[i];
      const Eigen::Vector2d ab = corners[i + 1] - a;
      const double length_sq = ab.squaredNorm();  // 0 for a zero goal depth
      const double t =
          length_sq > 1e-12 ? std::clamp((robot - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
      addStillSurface(id--, a + t * ab);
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
  addGoals();
  if (motion->mode != MotionRequest::Mode::walk_to_target) {
    // Standing is not an excuse to be walked into: back off from what comes too close.
    navigator_.resetProgress();
    last_step_ = navigator_.stand(params, field_obstacles_, obstacles->direction_unseen_s);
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
