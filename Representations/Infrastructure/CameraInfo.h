#pragma once
#include "Framework/Representation.h"

namespace cuefusion {

/// Intrinsics of the camera that took CameraImage (pinhole, no distortion).
struct CameraInfo {
  int width_px = 640;
  int height_px = 480;
  double horizontal_fov_rad = 0.8342;  ///< 47.8 deg: 58 deg diagonal at 4:3
  double vertical_fov_rad = 0.6423;    ///< 36.8 deg
  double fx_px = 0.0;                  ///< focal length in pixels (x)
  double fy_px = 0.0;                  ///< focal length in pixels (y)
  double cx_px = 0.0;                  ///< principal point x
  double cy_px = 0.0;                  ///< principal point y
};

CUEFUSION_REPRESENTATION(CameraInfo);

}  // namespace cuefusion
