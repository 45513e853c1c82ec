#pragma once
// Ground-truth obstacles for tests of what reads GroundTruth (PerceptOracle, the camera-rate
// tally): a robot at a distance and bearing from robot 0.

#include <cmath>

#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion::test {

/// A robot (footprint radius 0.15 m) `distance_m` away at `bearing_rad`, robot frame.
inline GroundTruthObstacle truthRobotAt(int id, double distance_m, double bearing_rad) {
  GroundTruthObstacle o;
  o.id = id;
  o.is_robot = true;
  o.position_m = {distance_m * std::cos(bearing_rad), distance_m * std::sin(bearing_rad)};
  o.distance_m = distance_m;
  o.bearing_rad = bearing_rad;
  o.radius_m = 0.15;
  return o;
}

}  // namespace cuefusion::test
