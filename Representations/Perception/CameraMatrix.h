#pragma once
#include <Eigen/Geometry>

#include "Framework/Representation.h"

namespace cuefusion {

/// The camera's pose on the robot this cycle (optical frame -> robot frame).
struct CameraMatrix {
  Eigen::Isometry3d camera_to_robot = Eigen::Isometry3d::Identity();
  bool valid = false;
};

CUEFUSION_REPRESENTATION(CameraMatrix);

}  // namespace cuefusion
