#pragma once
#include <deque>
#include <optional>
#include <vector>

#include "Framework/Module.h"
#include "Modules/Modeling/ErrorModels/SchemeErrorModels.h"
#include "Modules/Modeling/Tracking/DirectionMemory.h"
#include "Modules/Modeling/Tracking/MeasurementGrouping.h"
#include "Modules/Modeling/Tracking/ObstacleKalmanFilter.h"
#include "Modules/Modeling/Tracking/TemporalCue.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Infrastructure/OdometryData.h"
#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Perception/ColorObstaclePercept.h"
#include "Representations/Perception/FeatureObstaclePercept.h"
#include "Representations/Sensing/SonarObstaclePercept.h"

namespace cuefusion {

/// Parameters of ObstacleModel (see docs/fusion.md).
struct ObstacleModelParameters {
  std::string error_models_file = "error_models.yaml";  ///< in Config/Learned/
  double stale_time_s = 1.0;  ///< tracks in a sensor's view this long without being seen go
  /// Tracks outside every sensor's view (camera turned away, beyond the sonar) are predicted
  /// for this long before they are removed: the head sweep must not forget an obstacle.
  double unobserved_stale_time_s = 1.5;
  /// ... and this long while predicted nearer than near_memory_distance_m: beside the robot,
  /// too near for the camera and outside the sonar cones, nothing sees a walker that can
  /// touch the robot within seconds.
  double near_unobserved_stale_time_s = 1.5;
  double near_memory_distance_m = 0.0;  ///< the near zone's radius (0: no near zone)
  /// Tentative tracks (fewer than confirmed_updates updates) are removed after this long
  /// unseen: one-off false positives must not live on as predicted phantoms.
  double tentative_stale_time_s = 0.3;
  int confirmed_updates = 5;  ///< TrackedObstacle::confirmed from this many updates
  /// A track seen again after this long unseen restarts its velocity (0 +- initial std).
  double reacquire_after_s = 0.5;
  double camera_half_fov_rad = 0.42;  ///< horizontal, around the head yaw
  double camera_range_m = 4.0;        ///< obstacles beyond are not expected to be seen
  /// Nearer robots are cut off by the image's edges and mostly go undetected (rendered
  /// `crossing`: a detection in 30 % of the frames at 0.3-0.4 m, 71 % at 0.4-0.5 m, >= 85 %
  /// beyond), so the camera does not count them as missed; 0: it sees at any distance.
  double camera_min_range_m = 0.45;
  /// The camera misses a track only if this many stds of its range (along the line of sight)
  /// lie beyond camera_min_range_m (0: its mean alone). A walker 0.38 m beside the robot,
  /// tracked 0.1 m too far, is otherwise "missed" by a camera that cannot see it that near,
  /// and dropped while it is about to touch. (Margins on the other edges of the views cost
  /// collisions: docs/results-navigation.md, Session 19.)
  double camera_near_edge_sigmas = 0.0;
  double sonar_range_m = 1.2;  ///< centre distance the sonar reliably sees within
  int max_tracks = 16;
  int min_updates = 2;  ///< tracks are reported after this many updates (confirmed: see above)
  double acceleration_std_mps2 = 0.2;  ///< process noise (walking NAOs accelerate gently)
  double odometry_noise_fraction = 0.05;
  double initial_velocity_std_mps = 0.15;
  double max_speed_mps = 0.5;                  ///< obstacles (walking robots) are not faster
  double grouping_gate = 2.0;                  ///< |difference| <= gate * (sum of expected errors)
  double association_gate = 9.21;              ///< Mahalanobis^2 (chi^2, 2 dof, 99 %)
  double association_max_jump_m = 0.3;         ///< + gate x measurement std + speed x unseen
  double abs_error_to_std = 1.2533;            ///< std of a Gaussian / its mean absolute value
  double robot_velocity_inflation_s = 0.1;     ///< axes widen by robot speed * this
  double obstacle_velocity_inflation_s = 0.1;  ///< ... and by obstacle speed * this
  /// A sonar echo no camera measurement grouped with updates a track's range only (extended
  /// Kalman update): its bearing is just somewhere in the cone. Its track must lie in the cone
  /// and its range pass sonar_range_gate (chi^2, 1 dof); false: a position at the cone's axis.
  bool sonar_range_update = true;
  double sonar_range_gate = 6.63;
  double max_distance_m = 8.0;  ///< plausible measurements only
  /// Nearer than this after the bias is removed is inside the robot: dropped and counted (a
  /// bias learned for another percept source must not put obstacles at the robot's centre).
  double min_distance_m = 0.2;
  /// A camera distance that is only an upper bound (ImageObstacle::distance_is_upper_bound) is
  /// taken as uniform between this (two footprints touching) and the bound: its mean, with the
  /// uniform's mean absolute error instead of the learned model's (which describes estimates).
  double upper_bound_min_distance_m = 0.3;
  /// Negative information from the sonar: a camera measurement (VC, VM) inside a cone the sonar
  /// reads as empty, clearly nearer than that cone's free range (its distance minus
  /// sonar_contradiction_sigmas of its expected error, minus the obstacle's radius and the
  /// margin), is a false detection; it is dropped and counted. The sonar is trusted for this
  /// only up to sonar_free_trust_m (the paper trusts it to 1.5 m; a real NAO's sonar is reliable
  /// to about 0.7 m), and only where the obstacle's body reaches sonar_free_cone_margin_rad into
  /// a cone.
  bool sonar_free_space = true;
  double sonar_free_trust_m = 1.5;
  double sonar_free_cone_margin_rad = 0.1;
  double sonar_contradiction_sigmas = 2.0;
  double sonar_contradiction_margin_m = 0.1;
  double obstacle_radius_m = 0.12;  ///< a robot's surface is this much nearer than its centre
  /// Two tracks nearer than this are one obstacle (robots cannot overlap): merged.
  double merge_distance_m = 0.3;
  /// ... and only if their difference is this likely (chi^2, 2 dof; 0: distance alone) under
  /// both filters' covariances plus each track's last expected radial error and
  /// merge_extent_std_m. Two robots touching are two sharply tracked obstacles about
  /// merge_distance_m apart, not one obstacle seen twice.
  double merge_gate = 9.21;
  /// Std of where on a robot's body two of its detections fall, added to both covariances.
  double merge_extent_std_m = 0.04;
  /// A camera-only track behind a nearer track, within the nearer one's angular half-width
  /// (obstacle_radius_m at its distance) plus this, is hidden from the camera by it: its
  /// measurements were the nearer obstacle's with a wrong distance. Merged into it.
  double occlusion_bearing_margin_rad = 0.05;
  bool temporal_cues = true;        ///< Eq. 4 distance correction
  double temporal_history_s = 3.0;  ///< how far back bearings are kept
  double temporal_min_baseline_m = 0.1;
  double temporal_min_parallax_rad = 0.01;
  /// A pair's parallax must exceed this many of its own std (bearing noise of both bearings and
  /// the odometry's rotation error between them), else it is noise, not geometry.
  double temporal_min_parallax_sigmas = 3.0;
  /// Mahalanobis^2 gate (1 dof) of a triangulated distance against the track's prediction.
  double temporal_gate = 6.63;
  /// Fastest plausible obstacle (a walking NAO, with margin): faster bootstrapped velocities
  /// are rejected, not clipped, and their fixes are discarded.
  double plausible_speed_mps = 0.5;
  double fix_decorrelation_s = 0.5;          ///< fixes closer in time than this count as one
  double velocity_bootstrap_min_dt_s = 0.5;  ///< span of corrected positions for a velocity
  /// Eq. 4 assumes the obstacle still with this std until the fixes give a velocity with a
  /// smaller std (the bootstrap).
  double assumed_velocity_std_mps = 0.02;
  /// Eq. 4's obstacle motion before the fixes give a velocity: still, with
  /// assumed_velocity_std_mps (false: the paper's "assumed constant"), or the filter's velocity
  /// with its uncertainty (true, Config/). Assumed still, a walker's own motion is taken for
  /// parallax: near camera-only tracks in the navigation scenes are then 0.11 m off radially
  /// against 0.08 m (docs/results-navigation.md, "Session 18").
  bool temporal_motion_from_filter = false;
  double fusion_weight_exponent = 2.0;  ///< Eq. 3 weights ~ 1/error^this (1: paper's wording)
  /// TrackedObstacles::direction_unseen_s: sectors around the robot (0: not reported) and the
  /// age they are capped at.
  int direction_sectors = 36;
  double direction_unseen_cap_s = 30.0;
  template <class V>
  void visit(V& v) {
    v("error_models_file", error_models_file);
    v("direction_sectors", direction_sectors);
    v("direction_unseen_cap_s", direction_unseen_cap_s);
    v("stale_time_s", stale_time_s);
    v("unobserved_stale_time_s", unobserved_stale_time_s);
    v("near_unobserved_stale_time_s", near_unobserved_stale_time_s);
    v("near_memory_distance_m", near_memory_distance_m);
    v("tentative_stale_time_s", tentative_stale_time_s);
    v("confirmed_updates", confirmed_updates);
    v("reacquire_after_s", reacquire_after_s);
    v("camera_half_fov_rad", camera_half_fov_rad);
    v("camera_range_m", camera_range_m);
    v("camera_min_range_m", camera_min_range_m);
    v("camera_near_edge_sigmas", camera_near_edge_sigmas);
    v("sonar_range_m", sonar_range_m);
    v("max_tracks", max_tracks);
    v("min_updates", min_updates);
    v("acceleration_std_mps2", acceleration_std_mps2);
    v("odometry_noise_fraction", odometry_noise_fraction);
    v("initial_velocity_std_mps", initial_velocity_std_mps);
    v("max_speed_mps", max_speed_mps);
    v("grouping_gate", grouping_gate);
    v("association_gate", association_gate);
    v("association_max_jump_m", association_max_jump_m);
    v("abs_error_to_std", abs_error_to_std);
    v("robot_velocity_inflation_s", robot_velocity_inflation_s);
    v("obstacle_velocity_inflation_s", obstacle_velocity_inflation_s);
    v("sonar_range_update", sonar_range_update);
    v("sonar_range_gate", sonar_range_gate);
    v("max_distance_m", max_distance_m);
    v("min_distance_m", min_distance_m);
    v("upper_bound_min_distance_m", upper_bound_min_distance_m);
    v("sonar_free_space", sonar_free_space);
    v("sonar_free_trust_m", sonar_free_trust_m);
    v("sonar_free_cone_margin_rad", sonar_free_cone_margin_rad);
    v("sonar_contradiction_sigmas", sonar_contradiction_sigmas);
    v("sonar_contradiction_margin_m", sonar_contradiction_margin_m);
    v("obstacle_radius_m", obstacle_radius_m);
    v("merge_distance_m", merge_distance_m);
    v("merge_gate", merge_gate);
    v("merge_extent_std_m", merge_extent_std_m);
    v("occlusion_bearing_margin_rad", occlusion_bearing_margin_rad);
    v("temporal_cues", temporal_cues);
    v("temporal_history_s", temporal_history_s);
    v("temporal_min_baseline_m", temporal_min_baseline_m);
    v("temporal_min_parallax_rad", temporal_min_parallax_rad);
    v("temporal_min_parallax_sigmas", temporal_min_parallax_sigmas);
    v("temporal_gate", temporal_gate);
    v("plausible_speed_mps", plausible_speed_mps);
    v("fix_decorrelation_s", fix_decorrelation_s);
    v("velocity_bootstrap_min_dt_s", velocity_bootstrap_min_dt_s);
    v("assumed_velocity_std_mps", assumed_velocity_std_mps);
    v("temporal_motion_from_filter", temporal_motion_from_filter);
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
  Requires<JointAngles> joints{this};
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
  /// Bootstrapped velocities rejected as implausible since start-up.
  [[nodiscard]] long rejectedVelocities() const { return rejected_velocities_; }
  /// Camera measurements the sonar's free space contradicted, since start-up.
  [[nodiscard]] long contradictedTotal() const { return contradicted_total_; }
  /// Tracks merged into another (duplicates, occluded camera-only tracks) since start-up.
  [[nodiscard]] long mergedTotal() const { return merged_total_; }
  /// Tracks seen again after reacquire_after_s (their velocity restarted) since start-up.
  [[nodiscard]] long reacquisitions() const { return reacquisitions_; }

 private:
  /// A position whose distance came from Eq. 4, in the odometry frame.
  struct CorrectedFix {
    Eigen::Vector2d position_m;
    double time_s = 0.0;
    double var_m2 = 0.0;
  };
  /// The obstacle's own velocity (robot frame) from its corrected positions, with its std;
  /// until enough fixes exist the assumed motion: the filter's velocity and its major-axis
  /// std (temporal_motion_from_filter), else zero with assumed_velocity_std_mps.
  struct CueVelocity {
    Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
    double std_mps = 0.0;
    bool estimated = false;
    bool implausible = false;  ///< the fixes gave a speed no walking robot has
  };

  /// One obstacle's filter and the history the temporal cues need.
  struct Track {
    int id = 0;
    ObstacleKalmanFilter filter;
    double last_seen_s = 0.0;
    double missed_s = 0.0;  ///< time in a sensor's view without being seen, since last seen
    int updates = 0;
    unsigned schemes = 0;
    double distance_std_m = 0.0;
    bool corrected = false;
    std::deque<BearingObservation> bearings;  ///< vision bearings, oldest first
    /// Informative Eq. 4 positions (odometry frame), oldest first: the velocity bootstrap.
    std::deque<CorrectedFix> fixes;
    double last_bootstrap_s = -1e9;
  };

  void collectMeasurements(int& dropped, int& contradicted);
  /// Whether the sonar reads the place of this camera measurement as empty (see params).
  [[nodiscard]] bool contradictedBySonar(const SchemeMeasurement& m) const;
  void addMeasurement(Scheme scheme, double distance_m, double bearing_rad, bool bearing_known,
                      double cone_half_width_rad, int& dropped,
                      bool distance_is_upper_bound = false);
  /// Radial and tangential std of a fused measurement, inflated by the velocities.
  [[nodiscard]] Eigen::Matrix2d measurementCovariance(const FusedMeasurement& m, double radial_std,
                                                      double obstacle_speed_mps) const;
  /// The angle a robot's body (obstacle_radius_m) covers either side of its centre at this
  /// distance (floored at 5 cm).
  [[nodiscard]] double angularHalfWidth(double distance_m) const;
  /// Variance of a sonar echo's range (its learned error, widened by the robot's speed).
  [[nodiscard]] double rangeVariance(const FusedMeasurement& m) const;
  /// Replaces the distance by Eq. 4's when that is more certain; returns the radial std used.
  double applyTemporalCue(Track& track, FusedMeasurement& m, double radial_std);
  void bootstrapVelocity(Track& track);
  /// Squared Mahalanobis distance between two tracks for the merge gate (filter covariances,
  /// last expected radial errors and merge_extent_std_m).
  [[nodiscard]] double mergeMahalanobisSquared(const Track& a, const Track& b) const;
  /// Merges duplicate and occluded tracks into the track they belong to; returns how many.
  int mergeTracks();
  /// Whether a sensor should have seen this track now: inside the view of a camera that
  /// processed an image this cycle (with camera_near_edge_sigmas of its range beyond the near
  /// edge), or inside a sonar cone and not beyond its first echo.
  [[nodiscard]] bool observable(const Eigen::Vector2d& position_m,
                                const Eigen::Matrix2d& covariance) const;
  [[nodiscard]] CueVelocity cueVelocity(const Track& track) const;
  /// Marks the directions the camera (when it processed an image) and the sonar cones (when
  /// they read) looked at this cycle.
  void observeDirections();

  SchemeErrorModels models_ = SchemeErrorModels::paperDefaults();
  std::vector<SchemeMeasurement> measurements_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  std::optional<DirectionMemory> directions_;
  std::optional<Pose2D> last_odometry_;
  std::optional<double> last_time_s_;
  double robot_speed_mps_ = 0.0;
  int temporal_corrections_ = 0;
  int rejected_cues_ = 0;
  long rejected_velocities_ = 0;
  long reacquisitions_ = 0;
  long contradicted_total_ = 0;
  long merged_total_ = 0;
};

}  // namespace cuefusion
