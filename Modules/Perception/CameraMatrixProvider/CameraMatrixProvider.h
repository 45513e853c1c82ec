#pragma once
#include "Framework/Math/CameraGeometry.h"
#include "Framework/Module.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Perception/CameraMatrix.h"

namespace cuefusion {

/// Parameters of CameraMatrixProvider: the head kinematics that place the camera.
struct CameraMatrixProviderParameters {
  double neck_height_m = HeadKinematics{}.neck_height_m;
  double camera_forward_m = HeadKinematics{}.camera_forward_m;
  double camera_up_m = HeadKinematics{}.camera_up_m;
  double camera_tilt_rad = HeadKinematics{}.camera_tilt_rad;
  /// Joint readings outside these limits (or NaN) are rejected: the matrix stays invalid.
  double max_abs_head_yaw_rad = 2.09;
  double min_head_pitch_rad = -0.7;
  double max_head_pitch_rad = 0.55;
  template <class V>
  void visit(V& v) {
    v("neck_height_m", neck_height_m);
    v("camera_forward_m", camera_forward_m);
    v("camera_up_m", camera_up_m);
    v("camera_tilt_rad", camera_tilt_rad);
    v("max_abs_head_yaw_rad", max_abs_head_yaw_rad);
    v("min_head_pitch_rad", min_head_pitch_rad);
    v("max_head_pitch_rad", max_head_pitch_rad);
  }
  [[nodiscard]] HeadKinematics kinematics() const {
    return {neck_height_m, camera_forward_m, camera_up_m, camera_tilt_rad};
  }
};

/// Camera pose on the robot (optical frame -> robot frame) from the head joints.
class CameraMatrixProvider : public Module<CameraMatrixProviderParameters> {
 public:
  Requires<JointAngles> joints{this};
  Provides<CameraMatrix> camera_matrix{this};

  void update(CameraMatrix& out);
  /// Cycles whose joint readings were rejected (NaN or beyond the limits).
  [[nodiscard]] long rejectedTotal() const { return rejected_total_; }

 private:
  long rejected_total_ = 0;
};

}  // namespace cuefusion
