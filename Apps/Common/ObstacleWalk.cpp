#include "Apps/Common/ObstacleWalk.h"

#include <cmath>

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion::app {

Pose2D walkObstacle(const Pose2D& pose, const Eigen::Vector2d& velocity_mps, double dt_s,
                    double max_turn_radps) {
  Pose2D next = pose;
  next.translation_m += velocity_mps * dt_s;
  if (velocity_mps.squaredNorm() > 0.0)
    next.rotation_rad = turnTowards(
        pose.rotation_rad, std::atan2(velocity_mps.y(), velocity_mps.x()), max_turn_radps * dt_s);
  return next;
}

}  // namespace cuefusion::app
