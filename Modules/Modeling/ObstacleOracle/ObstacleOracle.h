#pragma once
#include <map>
#include <optional>
#include <random>

#include "Framework/Module.h"
#include "Modules/Modeling/Tracking/DirectionMemory.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion {

/// Parameters of ObstacleOracle.
struct ObstacleOracleParameters {
  double range_m = 4.0;             ///< obstacles whose centre is farther are not reported
  double position_noise_m = 0.0;    ///< std dev of the Gaussian position error per axis
  double velocity_noise_mps = 0.0;  ///< std dev of the Gaussian velocity error per axis
  /// Std reported in the covariances when the noise is smaller (the walker inflates obstacles
  /// by their reported uncertainty: docs/results-navigation.md measures how much that costs).
  double min_reported_position_std_m = 0.01;
  double min_reported_velocity_std_mps = 0.01;
  /// 0: every obstacle in range, always. > 0: only obstacles the camera (camera_half_fov_rad
  /// around the head yaw, from camera_min_range_m to range_m) saw in the last memory_s, each
  /// predicted from its last sighting at its then true velocity -- perfect perception limited
  /// to the camera's view.
  double memory_s = 0.0;
  double camera_half_fov_rad = 0.42;
  double camera_min_range_m = 0.45;  ///< nearer, the camera does not see (as PerceptOracle's)
  int seed = 1;                      ///< noise seed (combined with the robot id)
  /// TrackedObstacles::direction_unseen_s: sectors around the robot (0: not reported) and their
  /// cap. memory_s 0 knows every direction now (all 0); otherwise the camera's view is what
  /// was looked at.
  int direction_sectors = 36;
  double direction_unseen_cap_s = 30.0;
  template <class V>
  void visit(V& v) {
    v("range_m", range_m);
    v("position_noise_m", position_noise_m);
    v("velocity_noise_mps", velocity_noise_mps);
    v("min_reported_position_std_m", min_reported_position_std_m);
    v("min_reported_velocity_std_mps", min_reported_velocity_std_mps);
    v("memory_s", memory_s);
    v("camera_half_fov_rad", camera_half_fov_rad);
    v("camera_min_range_m", camera_min_range_m);
    v("seed", seed);
    v("direction_sectors", direction_sectors);
    v("direction_unseen_cap_s", direction_unseen_cap_s);
  }
};

/// An oracle, not a tracker: TrackedObstacles straight from the simulator's ground truth (every
/// obstacle within range_m, seen or not, with its true velocity) plus seeded Gaussian noise. It
/// bounds what perfect perception would give the walker (docs/results-navigation.md).
class ObstacleOracle : public Module<ObstacleOracleParameters> {
 public:
  Requires<FrameInfo> frame{this};
  Requires<GroundTruth> truth{this};
  Requires<JointAngles> joints{this};
  Provides<TrackedObstacles> tracked{this};

  void start(const ModuleContext& context) override;
  void update(TrackedObstacles& out);
  /// Cycles without valid ground truth (no obstacles were reported); non-finite obstacles are
  /// counted in TrackedObstacles::dropped_measurements.
  [[nodiscard]] long invalidTruthCycles() const { return invalid_truth_cycles_; }

 private:
  /// An obstacle's true state at its last sighting, in field coordinates.
  struct Sighting {
    Eigen::Vector2d position_m;
    Eigen::Vector2d velocity_mps;
    double time_s = 0.0;
  };
  /// An obstacle to report and when it was last seen.
  struct Recalled {
    GroundTruthObstacle obstacle;
    double seen_s = 0.0;
  };
  /// Finite and within range_m.
  [[nodiscard]] bool reportable(const GroundTruthObstacle& o) const;
  /// What is reported: every reportable obstacle now (memory_s 0), or those seen in the last
  /// memory_s, predicted since and still within range.
  std::vector<Recalled> reported();

  /// How long each direction has been outside the camera's view (memory_s > 0).
  std::vector<double> unseenDirections();

  std::map<int, Sighting> sightings_;
  std::optional<DirectionMemory> directions_;
  std::mt19937_64 rng_{1};
  long invalid_truth_cycles_ = 0;
  long dropped_total_ = 0;
};

}  // namespace cuefusion
