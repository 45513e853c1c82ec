#pragma once
#include "Framework/Representation.h"

namespace cuefusion {

/// Scheme US: the nearest sonar obstacle; bearing known only as left / right / both.
struct SonarObstaclePercept {
  enum class Side { none, left, right, both };
  bool valid = false;
  double distance_m = 0.0;
  Side side = Side::none;
  double bearing_rad = 0.0;  ///< centre of the cone(s) that saw it
  /// The echo came from the blind zone's edge: a sonar reads anything nearer as its minimum
  /// range, so the obstacle is this near or nearer.
  bool distance_is_upper_bound = false;
  /// Per cone, how far it is known to be empty this cycle: up to the first echo, or to the
  /// trusted range when nothing echoed; 0 when the reading was a dropout (nothing known).
  double left_free_m = 0.0;
  double right_free_m = 0.0;
  double left_axis_rad = 0.4363;  ///< the cones' axes (robot frame), as the SonarModel has them
  double right_axis_rad = -0.4363;
  double cone_half_width_rad = 0.5236;  ///< each cone hears within its axis +- this
  int rejected_readings = 0;  ///< readings dropped this cycle (NaN, out of range, dropout)
  int structure_echoes = 0;   ///< readings this cycle that the known field structure explains
};

CUEFUSION_REPRESENTATION(SonarObstaclePercept);

}  // namespace cuefusion
