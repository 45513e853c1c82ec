#pragma once
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "Framework/Module.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Perception/ColorObstaclePercept.h"
#include "Representations/Perception/FeatureObstaclePercept.h"
#include "Representations/Sensing/SonarObstaclePercept.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion {

/// How the oracle imitates one perception scheme.
struct OracleSchemeParameters {
  double detection_rate = 0.9;        ///< probability a visible obstacle is reported
  double false_positive_rate = 0.05;  ///< probability per cycle of one phantom obstacle
  double distance_noise = 0.1;        ///< Gaussian sigma relative to the distance
  double bearing_noise_rad = 0.05;    ///< Gaussian sigma
  double max_range_m = 4.0;
  double field_of_view_rad = 0.8342;  ///< centred on the head yaw (camera schemes)
  bool robots_only = true;            ///< static boxes are not reported
  /// Camera schemes: nearer obstacles are not reported, as the rendered detectors mostly miss
  /// robots cut off by the image's edges (ObstacleModel camera_min_range_m); 0: any distance.
  double min_range_m = 0.0;
  /// Camera schemes: [distance_m, rate] knots, ascending in distance; the detection rate is
  /// interpolated linearly between them and held beyond the ends (empty: detection_rate at
  /// every distance). How the rendered detectors' rate changes with distance.
  std::vector<std::vector<double>> detection_rate_by_distance{};
  /// Camera schemes: the detection rate of an obstacle whose bearing lies within a nearer
  /// obstacle's angular half-width (hiddenBehindNearer) is multiplied by this (1: occlusion
  /// not modelled, 0: a hidden obstacle is never reported). Partly hidden robots are still
  /// found by the rendered detectors sometimes.
  double hidden_rate_factor = 1.0;
  /// Where the rendered detectors' detection rate falls off (docs/results-navigation.md).
  static constexpr double kRenderedCameraMinRangeM = 0.45;
  /// The rate at a distance (detection_rate_by_distance, else detection_rate).
  [[nodiscard]] double detectionRateAt(double distance_m) const;
  template <class V>
  void visit(V& v) {
    v("detection_rate", detection_rate);
    v("detection_rate_by_distance", detection_rate_by_distance);
    v("hidden_rate_factor", hidden_rate_factor);
    v("false_positive_rate", false_positive_rate);
    v("distance_noise", distance_noise);
    v("bearing_noise_rad", bearing_noise_rad);
    v("max_range_m", max_range_m);
    v("field_of_view_rad", field_of_view_rad);
    v("robots_only", robots_only);
    v("min_range_m", min_range_m);
  }
};

/// Whether `o`'s bearing lies within the angular half-width (footprint radius seen from the
/// robot) of an obstacle of `all` nearer than it: its centre is hidden from the camera.
bool hiddenBehindNearer(const GroundTruthObstacle& o, const std::vector<GroundTruthObstacle>& all);

/// Why a scheme's parameters cannot work (empty when they can).
std::string oracleSchemeProblem(const OracleSchemeParameters& scheme);

/// Parameters of PerceptOracle: one block per scheme (VC, VM, US).
struct PerceptOracleParameters {
  std::uint64_t seed = 1;
  /// VC and VM are as blind up close as the rendered detectors.
  OracleSchemeParameters color{.detection_rate = 0.9,
                               .false_positive_rate = 0.05,
                               .distance_noise = 0.15,
                               .bearing_noise_rad = 0.05,
                               .max_range_m = 2.0,
                               .min_range_m = OracleSchemeParameters::kRenderedCameraMinRangeM};
  OracleSchemeParameters feature{.detection_rate = 0.7,
                                 .false_positive_rate = 0.05,
                                 .distance_noise = 0.1,
                                 .bearing_noise_rad = 0.03,
                                 .max_range_m = 4.0,
                                 .min_range_m = OracleSchemeParameters::kRenderedCameraMinRangeM};
  /// Sonar: field_of_view_rad is each cone's width around the sonar axes below.
  OracleSchemeParameters sonar{.detection_rate = 0.95,
                               .false_positive_rate = 0.02,
                               .distance_noise = 0.05,
                               .bearing_noise_rad = 0.0,
                               .max_range_m = 1.5,
                               .field_of_view_rad = 1.0472,
                               .robots_only = false};
  double sonar_left_axis_rad = 0.4363;
  double sonar_right_axis_rad = -0.4363;
  double sonar_min_range_m = 0.2;
  template <class V>
  void visit(V& v) {
    v("seed", seed);
    v("color", color);
    v("feature", feature);
    v("sonar", sonar);
    v("sonar_left_axis_rad", sonar_left_axis_rad);
    v("sonar_right_axis_rad", sonar_right_axis_rad);
    v("sonar_min_range_m", sonar_min_range_m);
  }
};

/// Sim2D ground truth turned into the three schemes' percepts with configured detection
/// rate, false positives, noise, range and field of view: fast behaviour tests without images.
class PerceptOracle : public Module<PerceptOracleParameters> {
 public:
  Requires<GroundTruth> truth{this};
  Requires<JointAngles> joints{this};
  Provides<ColorObstaclePercept> color{this};
  Provides<FeatureObstaclePercept> feature{this};
  Provides<SonarObstaclePercept> sonar{this};

  /// Seeds the streams; throws cuefusion::Error naming the scheme and key of parameters that
  /// cannot work.
  void start(const ModuleContext& context) override;
  void update(ColorObstaclePercept& out);
  void update(FeatureObstaclePercept& out);
  void update(SonarObstaclePercept& out);

 private:
  std::vector<ImageObstacle> camera(const OracleSchemeParameters& scheme, std::mt19937_64& rng);
  int robot_id_ = 0;
  std::array<std::mt19937_64, 3> rngs_;  ///< colour, feature, sonar
};

}  // namespace cuefusion
