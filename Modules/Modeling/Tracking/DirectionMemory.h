#pragma once
#include <vector>

#include "Framework/Math/DirectionSectors.h"

namespace cuefusion {

/// When a sensor last looked in each direction around the robot: equal sectors fixed in the
/// odometry frame (so that they stay put while the robot turns), read out in the robot frame.
/// What the robot has looked at recently is known (its obstacles are tracked); a direction
/// nobody has looked at for seconds may hold a walker nobody knows about.
class DirectionMemory {
 public:
  /// `sectors` < 1 is taken as 1.
  explicit DirectionMemory(int sectors);

  /// A sensor looked at bearings [low_rad, high_rad] (robot frame, low <= high, at most a
  /// full turn) at time_s while the robot's odometry heading was heading_rad. Marks every
  /// sector the span overlaps.
  void observe(double heading_rad, double low_rad, double high_rad, double time_s);

  /// Seconds since each robot-frame sector was last looked at, capped at cap_s (never looked
  /// at: cap_s), robot-frame sectors as directionSector() numbers them.
  [[nodiscard]] std::vector<double> unseen(double heading_rad, double time_s, double cap_s) const;

  [[nodiscard]] int sectors() const { return static_cast<int>(last_seen_s_.size()); }

 private:
  std::vector<double> last_seen_s_;  ///< per odometry-frame sector; -inf: never
};

}  // namespace cuefusion
