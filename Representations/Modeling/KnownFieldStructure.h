#pragma once
#include "Framework/Representation.h"

namespace cuefusion {

/// The field's fixed structure as the robot knows it (a Location's configuration, not the
/// simulator's truth): the barrier around the carpet, the goal posts and the nets, in the
/// field frame (origin at the centre, x towards the opponent goal). 0 switches a part off.
struct KnownFieldStructure {
  double barrier_half_x_m = 5.2;  ///< inner faces of the barrier: SPL carpet 10.4 x 7.4 m
  double barrier_half_y_m = 3.7;
  double goal_line_half_x_m = 4.5;  ///< the goal lines at x = +-4.5 m; 0: no goals
  double goal_half_width_m = 0.75;  ///< post centres at y = +-0.75 m
  double goal_depth_m = 0.5;        ///< the net's back, behind the goal line
  double goal_post_radius_m = 0.05;
};

CUEFUSION_REPRESENTATION(KnownFieldStructure);

}  // namespace cuefusion
