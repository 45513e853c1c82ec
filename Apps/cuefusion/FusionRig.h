#pragma once
// The rig behind `learn error-models`, `experiment h2` and `experiment table5`: robot 0 in a
// Sim2D world whose cognition runs the perception schemes (real modules on rendered frames,
// or PerceptOracle when they are unavailable), obstacle robots placed at known positions,
// and the matching of each scheme's measurements against the ground truth.

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Modules/Modeling/ErrorModels/SchemeErrorModels.h"
#include "Modules/Modeling/ObstacleModel/ObstacleModel.h"
#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::app::fusion {

/// Where the percepts come from.
enum class PerceptSource { real, oracle };

/// One scheme measurement paired with the obstacle it belongs to.
struct MatchedMeasurement {
  Scheme scheme = Scheme::vm;
  int obstacle_id = 0;
  double measured_distance_m = 0.0;
  double measured_bearing_rad = 0.0;
  double true_distance_m = 0.0;  ///< to the obstacle's centre
  double true_bearing_rad = 0.0;
  bool distance_is_upper_bound = false;  ///< ImageObstacle's flag: no distance estimate
};

/// One frame of one scheme against the truth.
struct SchemeFrame {
  std::vector<MatchedMeasurement> matched;
  int expected = 0;         ///< obstacles this scheme should report (in its view and range)
  int expected_found = 0;   ///< of which it reported
  int false_positives = 0;  ///< reports with no obstacle there
  /// The paper's detection (classification) accuracy of an image (§4, Tables 1-5): an image
  /// with obstacles is right when an obstacle is detected where one is and nothing is reported
  /// where none is; an image without is right when nothing is reported.
  [[nodiscard]] bool correct() const {
    if (false_positives > 0) return false;
    return expected > 0 ? expected_found > 0 : expected_found == 0;
  }
  /// Stricter than the paper: every expected obstacle reported, nothing else.
  [[nodiscard]] bool complete() const { return expected_found == expected && false_positives == 0; }
};

/// Obstacle robots and robot 0's camera/sonar geometry as the matcher sees them.
struct MatchLimits {
  double camera_yaw_rad = 0.0;        ///< head yaw: the camera's view centre
  double camera_half_fov_rad = 0.40;  ///< horizontal, slightly inside 47.8 / 2 degrees
  double vision_max_range_m = 4.0;
  double vision_min_visible_fraction = 0.5;
  double vision_bearing_gate_rad = 0.12;  ///< plus the obstacle's angular half-width
  double sonar_axis_rad = 0.4363;
  double sonar_half_cone_rad = 0.5236;
  double sonar_max_range_m = 1.45;  ///< to the obstacle's surface
  double sonar_distance_gate_m = 0.35;
};

/// Matches one frame's percepts of each scheme against the truth (robots only).
SchemeFrame matchVision(Scheme scheme, const std::vector<ImageObstacle>& detections,
                        const GroundTruth& truth, bool camera_rendered, const MatchLimits& limits);
SchemeFrame matchSonar(const SonarObstaclePercept& percept, const GroundTruth& truth,
                       const MatchLimits& limits);
/// Whether an obstacle should be seen by vision / by the sonar.
bool visionExpected(const GroundTruthObstacle& o, bool camera_rendered, const MatchLimits& limits);
bool sonarExpected(const GroundTruthObstacle& o, const MatchLimits& limits);

/// Robot 0 and `obstacles` robots in a Sim2D world with the chosen percept source.
class FusionRig {
 public:
  /// config_root: Config/; obstacles: number of obstacle robots (parked off the field until
  /// placed); walk_speed_mps > 0 makes robot 0 walk forward (go_to_target far ahead).
  FusionRig(const std::filesystem::path& config_root, const std::string& config_scenario,
            PerceptSource source, std::uint64_t seed, int obstacles, double walk_speed_mps,
            double head_yaw_rad = 0.0);
  ~FusionRig();
  FusionRig(const FusionRig&) = delete;
  FusionRig& operator=(const FusionRig&) = delete;

  sim2d::Simulator& sim() { return *sim_; }
  /// Places robot 0 (field frame).
  void placeRobot(const Pose2D& pose);
  /// Places obstacle k (0-based) at a position relative to robot 0's current pose, facing
  /// `facing_rad` (field frame); off_field parks it out of sight.
  void placeObstacleRelative(int k, const Eigen::Vector2d& position_robot_m, double facing_rad);
  void parkObstacle(int k);
  /// Obstacle k's field pose.
  [[nodiscard]] Pose2D obstaclePose(int k) const;
  void setObstaclePose(int k, const Pose2D& pose);
  /// One cognition cycle (render, perceive).
  void step();

  [[nodiscard]] const GroundTruth& truth() const;
  [[nodiscard]] const SonarObstaclePercept& sonar() const;
  [[nodiscard]] const ColorObstaclePercept& color() const;
  [[nodiscard]] const FeatureObstaclePercept& features() const;
  [[nodiscard]] const FrameInfo& frame() const;
  [[nodiscard]] const OdometryData& odometry() const;
  [[nodiscard]] bool cameraRendered() const { return source_ == PerceptSource::real; }
  /// This cycle's percepts of US, VC and VM (indexed by Scheme) matched against the truth.
  [[nodiscard]] std::array<SchemeFrame, 3> matchSchemes(const MatchLimits& limits) const;
  [[nodiscard]] PerceptSource source() const { return source_; }
  [[nodiscard]] const std::filesystem::path& configRoot() const { return config_root_; }

  /// A fresh ObstacleModel bound to this rig's percepts, with the configured parameters
  /// (Config/Default/ObstacleModel.yaml) and the given error models.
  [[nodiscard]] std::unique_ptr<ObstacleModel> makeObstacleModel(
      const SchemeErrorModels& models, const ObstacleModelParameters* override_params = nullptr);

 private:
  std::filesystem::path config_root_;
  PerceptSource source_;
  std::unique_ptr<sim2d::Simulator> sim_;
};

/// The config scenario whose modules.yaml selects robot 0's percept providers, and what it is.
struct PerceptChoice {
  std::string config_scenario;  ///< e.g. fusion-real
  PerceptSource source = PerceptSource::real;
  std::string fallback_reason;  ///< non-empty when the oracle stands in for real modules
};

/// `requested` empty: fusion-real when the vision modules' learned files exist, else
/// fusion-oracle (with the reason). Otherwise that scenario; it is the oracle when both vision
/// percepts come from PerceptOracle.
PerceptChoice choosePercepts(const std::filesystem::path& config_root,
                             const std::string& requested);

/// Mean and std of a set of values.
struct Stat {
  double mean = 0.0;
  double std = 0.0;
  std::size_t n = 0;
};
Stat stat(const std::vector<double>& values);

}  // namespace cuefusion::app::fusion
