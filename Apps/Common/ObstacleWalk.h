// How experiment h2's obstacle walks: it keeps a velocity the experiment draws (a new heading
// and speed every second) and turns its body towards the way it walks as fast as a NAO turns,
// so the camera sees its front, sides and back in turn, as it sees any robot that walks about.
#pragma once

#include <Eigen/Core>

#include "Representations/Pose2D.h"

namespace cuefusion::app {

/// The obstacle's pose dt_s later: moved by velocity_mps * dt_s (field frame) and, while it
/// walks, turned towards the velocity's direction by at most max_turn_radps * dt_s. Standing
/// (zero velocity), it keeps its facing.
Pose2D walkObstacle(const Pose2D& pose, const Eigen::Vector2d& velocity_mps, double dt_s,
                    double max_turn_radps);

}  // namespace cuefusion::app
