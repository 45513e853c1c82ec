#pragma once

namespace cuefusion {

/// An obstacle found in the camera image: where, and where that puts it relative to the robot.
struct ImageObstacle {
  int x_px = 0;  ///< image box, top-left corner and size
  int y_px = 0;
  int width_px = 0;
  int height_px = 0;
  double distance_m = 0.0;   ///< ground distance from the robot origin
  double bearing_rad = 0.0;  ///< left-positive, robot frame
  double score = 0.0;        ///< scheme-specific confidence (match count, pixel count, ...)
  /// distance_m is only an upper bound: the robot was cut off by the image's top, bottom and a
  /// side, so the visible width underestimates its size (a robot beside the camera).
  bool distance_is_upper_bound = false;
};

}  // namespace cuefusion
