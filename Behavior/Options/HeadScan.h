#pragma once
#include "Behavior/Engine/Option.h"
#include "Behavior/Options/BehaviorWorld.h"

namespace cuefusion {

/// Parameters of HeadScan.
struct HeadScanParameters {
  double sweep_amplitude_rad = 0.5;  ///< either side of the walking direction
  double sweep_period_s = 3.0;
  double max_yaw_rad = 1.0;  ///< keeps the path ahead in view (NAO limit: 2.08)
  double pitch_rad = 0.35;
  double speed_radps = 2.0;
  double near_obstacle_m = 1.2;     ///< look at an obstacle nearer than this
  double release_obstacle_m = 1.5;  ///< back to sweeping when none is nearer than this
  double min_look_s = 0.5;          ///< look at least this long (no head flicker)
  double side_offset_rad = 0.25;    ///< aim at the obstacle's side towards the path
  /// Yaw limit while looking at a near obstacle (it may be beside the robot; NAO limit 2.08).
  double look_max_yaw_rad = 2.0;
  template <class V>
  void visit(V& v) {
    v("sweep_amplitude_rad", sweep_amplitude_rad);
    v("sweep_period_s", sweep_period_s);
    v("max_yaw_rad", max_yaw_rad);
    v("pitch_rad", pitch_rad);
    v("speed_radps", speed_radps);
    v("near_obstacle_m", near_obstacle_m);
    v("release_obstacle_m", release_obstacle_m);
    v("min_look_s", min_look_s);
    v("side_offset_rad", side_offset_rad);
    v("look_max_yaw_rad", look_max_yaw_rad);
  }
};

/// States of HeadScan.
enum class HeadScanState { sweep, look_at_obstacle };

/// Keeps the path ahead in view: sweeps the head yaw across the walking direction and, when
/// a tracked obstacle is near, looks at its side that faces the path. Reads the
/// MotionRequest written earlier this cycle for the walking direction.
class HeadScan : public StateOption<HeadScanState> {
 public:
  HeadScan(const BehaviorWorld& world, const HeadScanParameters& parameters);

 private:
  std::optional<HeadScanState> next() override;
  void action(OptionCycle& cycle) override;
  [[nodiscard]] double walkingDirection() const;
  [[nodiscard]] const TrackedObstacle* nearestObstacle() const;

  const BehaviorWorld& world_;
  const HeadScanParameters& params_;
};

}  // namespace cuefusion
