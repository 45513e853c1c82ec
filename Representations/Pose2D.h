#pragma once
#include <Eigen/Core>

namespace cuefusion {

/// A pose in the plane: translation in metres, rotation in radians (counter-clockwise).
struct Pose2D {
  Eigen::Vector2d translation_m = Eigen::Vector2d::Zero();
  double rotation_rad = 0.0;
};

}  // namespace cuefusion
