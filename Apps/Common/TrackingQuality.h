// Tracking quality of a robot's TrackedObstacles against the simulator's truth, accumulated
// over a run: what the walker is given near the robot, where a wrong estimate costs a contact.
#pragma once
#include <map>
#include <nlohmann/json.hpp>

#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion::app {

/// Where an obstacle counts as near, and when a track is that obstacle.
struct TrackingQualityOptions {
  double near_m = 1.2;           ///< true robots with centres nearer than this are scored
  double match_m = 0.35;         ///< a confirmed track this close is the obstacle's track
  double phantom_clear_m = 0.5;  ///< a near confirmed track with no truth this close: phantom
  /// A track unseen this long after a sighting has left the view: its velocity error at that
  /// sighting is what the walker goes on remembering.
  double left_view_after_s = 1.0;
};

/// Sums of per-cycle tracking errors for near obstacles (robots only; static obstacles are
/// not tracked by the walker's sensors in the navigation scenes).
class TrackingQuality {
 public:
  explicit TrackingQuality(TrackingQualityOptions options = {}) : options_(options) {}

  /// Scores one cycle of one run at `time_s` (one accumulator per run: track ids are a run's).
  void add(double time_s, const TrackedObstacles& tracks, const GroundTruth& truth);
  /// Adds another accumulator's sums (trials of one policy).
  void merge(const TrackingQuality& other);
  /// {"near_obstacle_cycles", "missed_fraction", "position_error_m", "velocity_error_mps",
  ///  "position_nees", "phantoms_per_cycle", "left_view", "velocity_error_left_view_mps"};
  /// errors are means over matched cycles; the last two count and average the confirmed
  /// tracks that went unseen for left_view_after_s, at their last sighting (a true robot within
  /// match_m of the track then, at any distance).
  [[nodiscard]] nlohmann::json summary() const;

 private:
  void recordLastSightings(double time_s, const TrackedObstacles& tracks, const GroundTruth& truth);

  TrackingQualityOptions options_;
  long cycles_ = 0;
  long near_ = 0;
  long missed_ = 0;
  long matched_ = 0;
  double position_error_sum_ = 0.0;
  double velocity_error_sum_ = 0.0;
  double nees_sum_ = 0.0;
  long phantoms_ = 0;
  long left_view_ = 0;
  double left_view_velocity_error_sum_ = 0.0;
  /// Velocity error at each confirmed track's latest sighting, until it leaves the view.
  std::map<int, double> last_sighting_error_;
};

}  // namespace cuefusion::app
