#include "Modules/Perception/CameraMatrixProvider/CameraMatrixProvider.h"

#include <cmath>

#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void CameraMatrixProvider::update(CameraMatrix& out) {
  const double yaw = joints->head_yaw_rad;
  const double pitch = joints->head_pitch_rad;
  const bool usable = std::isfinite(yaw) && std::isfinite(pitch) &&
                      std::abs(yaw) <= params.max_abs_head_yaw_rad &&
                      pitch >= params.min_head_pitch_rad && pitch <= params.max_head_pitch_rad;
  if (!usable) {
    ++rejected_total_;
    out.valid = false;
    return;
  }
  out.camera_to_robot = cameraToRobot(params.kinematics(), yaw, pitch);
  out.valid = true;
}

CUEFUSION_MODULE(CameraMatrixProvider, "Perception")

}  // namespace cuefusion
