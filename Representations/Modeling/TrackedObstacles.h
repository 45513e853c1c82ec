#pragma once
#include <Eigen/Core>
#include <vector>

#include "Framework/Representation.h"

namespace cuefusion {

/// One obstacle tracked by a Kalman filter, in robot coordinates.
struct TrackedObstacle {
  int id = 0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< x forward, y left
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  Eigen::Matrix2d position_covariance = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d velocity_covariance = Eigen::Matrix2d::Zero();  ///< of velocity_mps
  double distance_m = 0.0;
  double bearing_rad = 0.0;
  double last_seen_s = 0.0;
  int updates = 0;
  unsigned schemes = 0;               ///< bit mask of ObstacleScheme seen in the last update
  double distance_std_m = 0.0;        ///< radial std of the position estimate
  double bearing_std_rad = 0.0;       ///< its tangential std, as an angle
  bool temporally_corrected = false;  ///< last update's distance came from Eq. 4
  /// Updated often enough to be an obstacle, not a one-off false detection (tentative tracks
  /// are reported too, for inspection; what acts on obstacles uses the confirmed ones).
  bool confirmed = false;
};

/// Bits of TrackedObstacle::schemes.
enum ObstacleScheme : unsigned { scheme_us = 1U, scheme_vc = 2U, scheme_vm = 4U };

/// The obstacle model's tracks (kept across cycles by its provider).
struct TrackedObstacles {
  std::vector<TrackedObstacle> obstacles;
  int dropped_measurements = 0;  ///< bad measurements (NaN, negative distance) this cycle
  long dropped_total = 0;        ///< ... since start-up
  int merged_tracks = 0;         ///< duplicates and occluded camera-only tracks merged this cycle
  int contradicted_measurements = 0;  ///< camera measurements in sonar free space this cycle
  long contradicted_total = 0;        ///< ... since start-up
  int temporal_corrections = 0;       ///< distances corrected by Eq. 4 this cycle
  int rejected_temporal_cues = 0;     ///< Eq. 4 pairs refused this cycle (noise parallax, gate)
  /// Seconds since a sensor last looked in each direction, per equal sector around the robot
  /// (robot frame; sector k centred at bearing -pi + (k + 0.5) * 2 pi / size), capped; empty
  /// when the provider does not know. A direction unseen for long may hold an unknown walker.
  std::vector<double> direction_unseen_s;
};

CUEFUSION_PERSISTENT_REPRESENTATION(TrackedObstacles);

}  // namespace cuefusion
