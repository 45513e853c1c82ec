#pragma once
#include "Framework/Representation.h"

namespace cuefusion {

/// Progress of the navigation behaviour along its waypoints.
struct BehaviorStatus {
  int waypoint_index = 0;  ///< the waypoint being walked to (or the last one when finished)
  int waypoint_count = 0;
  bool finished = false;  ///< arrived at the last waypoint and standing
  double distance_to_waypoint_m = 0.0;
};

CUEFUSION_REPRESENTATION(BehaviorStatus);

}  // namespace cuefusion
