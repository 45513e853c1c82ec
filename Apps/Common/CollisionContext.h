// What robot 0 knew about each robot before touching it: the navigation experiment's account of
// a collision (where the partner was, when robot 0 last had a track on it, how long it had been
// too near for the camera).
#pragma once
#include <map>
#include <optional>

#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion::app {

/// When a track is a robot's, and what is too near for the camera.
struct CollisionContextOptions {
  double match_m = 0.35;  ///< a confirmed track this close to a robot's centre is its track
  /// The camera's near edge (ObstacleModel camera_min_range_m): nearer, the rendered detectors
  /// find a robot less often (VC about half the frames, VM a third or fewer: experiment
  /// camera-rates).
  double blind_m = 0.45;
};

/// One robot as robot 0 saw it, as of the last cycle added.
struct PartnerContext {
  double bearing_rad = 0.0;  ///< robot frame, truth
  double distance_m = 0.0;   ///< centre distance, truth
  /// Since a confirmed track was last within match_m of it (0: tracked now; none: never).
  std::optional<double> untracked_s;
  double too_near_s = 0.0;  ///< how long it has been nearer than blind_m without a break
};

/// Follows every robot in GroundTruth over a run, one add() per cycle.
class CollisionContext {
 public:
  explicit CollisionContext(CollisionContextOptions options = {}) : options_(options) {}

  void add(double time_s, const TrackedObstacles& tracks, const GroundTruth& truth);
  /// The robot with this id as of the last add() (none: not in the truth then).
  [[nodiscard]] std::optional<PartnerContext> partner(int robot_id) const;

 private:
  struct History {
    double bearing_rad = 0.0;
    double distance_m = 0.0;
    std::optional<double> tracked_s;  ///< last time it had a track
    std::optional<double> too_near_since_s;
    double seen_s = -1.0;  ///< the cycle it was last in the truth
  };
  CollisionContextOptions options_;
  std::map<int, History> robots_;
  double now_s_ = 0.0;
};

}  // namespace cuefusion::app
