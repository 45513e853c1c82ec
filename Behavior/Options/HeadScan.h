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
  /// Among the tracks nearer than near_obstacle_m, the one unseen longest (per metre of
  /// distance) is looked at once it is unseen this long; else the nearest.
  double refresh_after_s = 0.5;
  double min_target_s = 0.3;  ///< keep looking at one track at least this long
  /// Every glance_interval_s (0: never) the head looks to one side (alternating) at
  /// glance_yaw_rad for glance_hold_s: walkers beside and behind are outside the camera and
  /// the sonar cones otherwise.
  double glance_interval_s = 0.0;
  /// While an obstacle is nearer than crowded_distance_m, glance this often instead (0: as
  /// glance_interval_s): walkers near the robot need to be seen again before their tracks
  /// have drifted, far ones do not.
  double crowded_glance_interval_s = 0.0;
  double crowded_distance_m = 1.5;
  double glance_yaw_rad = 1.8;
  double glance_hold_s = 0.3;
  /// A near track whose own predicted path (constant velocity, within threat_horizon_s; 0:
  /// off) comes nearer than threat_distance_m to the robot's centre (or is that near already)
  /// is a threat: the head
  /// looks at the nearest threat rather than at the nearest or the stalest track, so that
  /// the walker coming at the robot stays measured (glances still happen).
  double threat_horizon_s = 2.0;
  double threat_distance_m = 0.7;
  /// While the robot stands (no walk target) there is no path to keep in view: the head
  /// surveys survey_amplitude_rad to either side over survey_period_s instead (no glances),
  /// and looks at a near track only when it is a threat or has gone unseen refresh_after_s.
  /// 0: the walking sweep around straight ahead. At 1.8 rad and 6 s the yaw moves at up to
  /// 1.9 rad/s and the camera sees to 2.2 rad either side.
  double survey_amplitude_rad = 1.8;
  double survey_period_s = 6.0;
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
    v("refresh_after_s", refresh_after_s);
    v("min_target_s", min_target_s);
    v("glance_interval_s", glance_interval_s);
    v("crowded_glance_interval_s", crowded_glance_interval_s);
    v("crowded_distance_m", crowded_distance_m);
    v("glance_yaw_rad", glance_yaw_rad);
    v("glance_hold_s", glance_hold_s);
    v("threat_horizon_s", threat_horizon_s);
    v("threat_distance_m", threat_distance_m);
    v("survey_amplitude_rad", survey_amplitude_rad);
    v("survey_period_s", survey_period_s);
  }
};

/// States of HeadScan.
enum class HeadScanState { sweep, look_at_obstacle, glance, survey };

/// Keeps the path ahead in view: sweeps the head yaw across the walking direction and, when
/// a tracked obstacle is near, looks at its side that faces the path; standing, surveys the
/// whole head range (survey_amplitude_rad). Reads the MotionRequest written earlier this
/// cycle for the walking direction.
class HeadScan : public StateOption<HeadScanState> {
 public:
  HeadScan(const BehaviorWorld& world, const HeadScanParameters& parameters);

 private:
  std::optional<HeadScanState> next() override;
  void action(OptionCycle& cycle) override;
  [[nodiscard]] double walkingDirection() const;
  [[nodiscard]] const TrackedObstacle* nearestObstacle() const;
  /// The near track to look at: the nearest threat (unless another target is younger than
  /// min_target_s), else the one kept for min_target_s, else the stalest (if unseen for
  /// refresh_after_s), else the nearest.
  const TrackedObstacle* target();
  /// Among the tracks within near_obstacle_m (and release_obstacle_m) unseen for
  /// refresh_after_s, the one unseen longest per metre of distance (none: null).
  [[nodiscard]] const TrackedObstacle* stalestNearTrack() const;
  /// The nearest near track whose predicted path comes within threat_distance_m (none: null).
  [[nodiscard]] const TrackedObstacle* threat() const;
  [[nodiscard]] double glanceDuration() const;
  /// Standing with a survey configured: no path to keep in view.
  [[nodiscard]] bool surveying() const;
  /// Whether a near obstacle needs the head: walking, any nearer than `distance_m`;
  /// surveying, a threat or a near track unseen refresh_after_s.
  [[nodiscard]] bool obstacleNeedsLook(double distance_m) const;

  int target_id_ = -1;
  double target_since_s_ = -1e9;
  double last_glance_s_ = 0.0;
  double glance_side_ = 1.0;  ///< +1 left, -1 right (alternates)

  const BehaviorWorld& world_;
  const HeadScanParameters& params_;
};

}  // namespace cuefusion
