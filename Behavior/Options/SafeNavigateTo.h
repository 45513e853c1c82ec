#pragma once
#include <vector>

#include "Behavior/Engine/Option.h"
#include "Behavior/Options/BehaviorWorld.h"

namespace cuefusion {

/// A point on the field to walk to.
struct Waypoint {
  double x_m = 0.0;
  double y_m = 0.0;
  template <class V>
  void visit(V& v) {
    v("x_m", x_m);
    v("y_m", y_m);
  }
};

/// Parameters of SafeNavigateTo.
struct SafeNavigateToParameters {
  std::vector<Waypoint> waypoints;    ///< field coordinates, walked in order
  double arrival_tolerance_m = 0.15;  ///< a waypoint is reached this close
  double speed_fraction = 1.0;        ///< of the walk limits
  /// Finished, but pushed (or backed off) farther than this from the last waypoint: walk back
  /// to it (0: stand wherever it ends up). Beyond arrival_tolerance_m, so that a robot
  /// standing at the edge of its tolerance does not flicker between standing and walking.
  double return_distance_m = 0.3;
  template <class V>
  void visit(V& v) {
    v("waypoints", waypoints);
    v("arrival_tolerance_m", arrival_tolerance_m);
    v("speed_fraction", speed_fraction);
    v("return_distance_m", return_distance_m);
  }
};

/// States of SafeNavigateTo.
enum class SafeNavigateToState { wait_for_pose, walk, finished };

/// Walks to each waypoint in turn (the PotentialFieldWalker keeps it safe), declares arrival
/// within a tolerance and stands at the end, walking back to the last waypoint when moved
/// farther than return_distance_m from it; stands while the pose is unknown.
class SafeNavigateTo : public StateOption<SafeNavigateToState> {
 public:
  SafeNavigateTo(const BehaviorWorld& world, const SafeNavigateToParameters& parameters);

 private:
  void onActivate() override { index_ = 0; }
  std::optional<SafeNavigateToState> next() override;
  void action(OptionCycle& cycle) override;
  [[nodiscard]] double distanceToWaypoint() const;

  const BehaviorWorld& world_;
  const SafeNavigateToParameters& params_;
  std::size_t index_ = 0;
};

}  // namespace cuefusion
