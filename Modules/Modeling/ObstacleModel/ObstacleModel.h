#pragma once
#include <deque>
#include <optional>
#include <vector>

#include "Framework/Module.h"
#include "Modules/Modeling/ErrorModels/SchemeErrorModels.h"
#include "Modules/Modeling/Tracking/MeasurementGrouping.h"
#include "Modules/Modeling/Tracking/ObstacleKalmanFilter.h"
#include "Modules/Modeling/Tracking/TemporalCue.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/OdometryData.h"
#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Perception/ColorObstaclePercept.h"
#include "Representations/Perception/FeatureObstaclePercept.h"
#include "Representations/Sensing/SonarObstaclePercept.h"

namespace cuefusion {

/// Parameters of ObstacleModel (see docs/fusion.md).
struct ObstacleModelParameters {
  std::string error_models_file = "error_models.yaml";  ///< in Config/Learned/
  double stale_time_s = 1.0;  ///< tracks not seen for this long are removed
  int max_tracks = 16;
  int min_updates = 2;                 ///< tracks are reported after this many updates
  double acceleration_std_mps2 = 0.5;  ///< process noise of the constant-velocity model
  double odometry_noise_fraction = 0.05;
  double initial_velocity_std_mps = 0.3;
  double max_speed_mps = 1.0;                  ///< obstacles (walking robots) are not faster
  double grouping_gate = 2.0;                  ///< |difference| <= gate * (sum of expected errors)
  double association_gate = 9.21;              ///< Mahalanobis^2 (chi^2, 2 dof, 99 %)
  double abs_error_to_std = 1.2533;            ///< std of a Gaussian / its mean absolute value
  double robot_velocity_inflation_s = 0.1;     ///< axes widen by robot speed * this
  double obstacle_velocity_inflation_s = 0.1;  ///< ... and by obstacle speed * this
  double sonar_cone_half_width_rad = 0.5236;   ///< one sensor's cone (60 deg)
  double sonar_both_half_width_rad = 0.9599;   ///< both sensors: the union of the cones
  double max_distance_m = 8.0;                 ///< plausible measurements only
  bool temporal_cues = true;                   ///< Eq. 4 distance correction
  double temporal_history_s = 3.0;             ///< how far back bearings are kept
  double temporal_min_baseline_m = 0.1;
  double temporal_min_parallax_rad = 0.01;
  double velocity_bootstrap_min_dt_s = 0.5;  ///< span of corrected positions for a velocity
  double assumed_velocity_std_mps = 0.02;    ///< Eq. 4 before the velocity is bootstrapped
  double fusion_weight_exponent = 2.0;       ///< Eq. 3 weights ~ 1/error^this (1: paper's wording)
  template <class V>
  void visit(V& v) {
    v("error_models_file", error_models_file);
    v("stale_time_s", stale_time_s);
    v("max_tracks", max_tracks);
    v("min_updates", min_updates);
    v("acceleration_std_mps2", acceleration_std_mps2);
    v("odometry_noise_fraction", odometry_noise_fraction);
    v("initial_velocity_std_mps", initial_velocity_std_mps);
    v("max_speed_mps", max_speed_mps);
    v("grouping_gate", grouping_gate);
    v("association_gate", association_gate);
    v("abs_error_to_std", abs_error_to_std);
    v("robot_velocity_inflation_s", robot_velocity_inflation_s);
    v("obstacle_velocity_inflation_s", obstacle_velocity_inflation_s);
    v("sonar_cone_half_width_rad", sonar_cone_half_width_rad);
    v("sonar_both_half_width_rad", sonar_both_half_width_rad);
    v("max_distance_m", max_distance_m);
    v("temporal_cues", temporal_cues);
    v("temporal_history_s", temporal_history_s);
    v("temporal_min_baseline_m", temporal_min_baseline_m);
    v("temporal_min_parallax_rad", temporal_min_parallax_rad);
    v("velocity_bootstrap_min_dt_s", velocity_bootstrap_min_dt_s);
    v("assumed_velocity_std_mps", assumed_velocity_std_mps);
    v("fusion_weight_exponent", fusion_weight_exponent);
  }
};

/// Fuses US, VC and VM obstacle measurements into Kalman-filtered tracks (paper §3.3, §3.4):
/// groups agreeing measurements with the learned error models, weights them with Eq. 3,
/// corrects distances with temporal cues (Eq. 4) and tracks position and velocity.
class ObstacleModel : public Module<ObstacleModelParameters> {
 public:
  Requires<FrameInfo> frame{this};
  Requires<OdometryData> odometry{this};
  Requires<SonarObstaclePercept> sonar{this};
  Requires<ColorObstaclePercept> color{this};
  Requires<FeatureObstaclePercept> features{this};
  Provides<TrackedObstacles> tracked{this};

  /// Loads the learned error models (Config/Learned/<error_models_file>; "" = paper defaults).
  void start(const ModuleContext& context) override;
  void update(TrackedObstacles& out);

  /// Sets the error models directly (tests, tools).
  void setErrorModels(const SchemeErrorModels& models) { models_ = models; }
  [[nodiscard]] const SchemeErrorModels& errorModels() const { return models_; }
  /// This frame's measurements after validation (inspection and tests).
  [[nodiscard]] const std::vector<SchemeMeasurement>& lastMeasurements() const {
    return measurements_;
  }

 private:
  /// A position whose distance came from Eq. 4, in the odometry frame.
  struct CorrectedFix {
    Eigen::Vector2d position_m;
    double time_s = 0.0;
    double var_m2 = 0.0;
  };
  /// The obstacle's own velocity (robot frame) from its corrected positions, with its std;
  /// zero with assumed_velocity_std_mps until enough fixes exist ("assumed constant").
  struct CueVelocity {
    Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
    double std_mps = 0.0;
    bool estimated = false;
  };

  /// One obstacle's filter and the history the temporal cues need.
  struct Track {
    int id = 0;
    ObstacleKalmanFilter filter;
    double last_seen_s = 0.0;
    int updates = 0;
    unsigned schemes = 0;
    double distance_std_m = 0.0;
    bool corrected = false;
    std::deque<BearingObservation> bearings;  ///< vision bearings, oldest first
    /// Informative Eq. 4 positions (odometry frame), oldest first: the velocity bootstrap.
    std::deque<CorrectedFix> fixes;
    double last_bootstrap_s = -1e9;
  };

  void collectMeasurements(int& dropped);
  void addMeasurement(Scheme scheme, double distance_m, double bearing_rad, bool bearing_known,
                      double cone_half_width_rad, int& dropped);
  /// Radial and tangential std of a fused measurement, inflated by the velocities.
  [[nodiscard]] Eigen::Matrix2d measurementCovariance(const FusedMeasurement& m, double radial_std,
                                                      double obstacle_speed_mps) const;
  /// Replaces the distance by Eq. 4's when that is more certain; returns the radial std used.
  double applyTemporalCue(Track& track, FusedMeasurement& m, double radial_std);
  void bootstrapVelocity(Track& track);
  [[nodiscard]] CueVelocity cueVelocity(const Track& track) const;

  SchemeErrorModels models_ = SchemeErrorModels::paperDefaults();
  std::vector<SchemeMeasurement> measurements_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  std::optional<Pose2D> last_odometry_;
  std::optional<double> last_time_s_;
  double robot_speed_mps_ = 0.0;
  int temporal_corrections_ = 0;
};

}  // namespace cuefusion
