// How often the camera schemes report a robot in the camera's view, by its distance and
// whether a nearer robot hides its centre: the measurement PerceptOracle's per-distance
// detection rates are fitted to (`cuefusion experiment camera-rates`).
#pragma once

#include <array>
#include <vector>

#include "Representations/Perception/ImageObstacle.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion::app {

/// What counts as in view and as a detection of a robot.
struct CameraRateGates {
  double half_fov_rad = 0.4171;      ///< PerceptOracle's camera field of view, halved
  double bearing_gate_rad = 0.15;    ///< a percept this near in bearing ...
  double distance_gate = 0.3;        ///< ... and within this fraction of the distance ...
  double min_distance_gate_m = 0.2;  ///< ... or this many metres, whichever is larger
};

/// Counts of one distance bin and visibility, per scheme (0: VC, 1: VM).
struct CameraRateCell {
  long robots = 0;                             ///< robot-frames in view
  std::array<long, 2> detected{};              ///< of which a percept of the scheme matched
  std::array<double, 2> relative_error_sum{};  ///< sum of |measured / true - 1| of the matches
};

/// Robot-frame counts by distance bin (bin_edges_m) for visible and hidden robots.
class CameraRateTally {
 public:
  CameraRateTally(std::vector<double> bin_edges_m, CameraRateGates gates);

  /// One cycle: the robots of `truth` inside the view around `head_yaw_rad`, against this
  /// cycle's VC and VM percepts.
  void add(const GroundTruth& truth, double head_yaw_rad, const std::vector<ImageObstacle>& color,
           const std::vector<ImageObstacle>& feature);
  /// Adds another tally with the same bins.
  void merge(const CameraRateTally& other);

  [[nodiscard]] const std::vector<double>& binEdges() const { return edges_; }
  /// Cell of bin `bin` (robots at [edge bin, edge bin+1)), hidden or not.
  [[nodiscard]] const CameraRateCell& cell(std::size_t bin, bool hidden) const {
    return cells_[2 * bin + (hidden ? 1 : 0)];
  }
  [[nodiscard]] std::size_t bins() const { return edges_.size() - 1; }
  /// Cycles with a valid truth.
  [[nodiscard]] long cycles() const { return cycles_; }
  /// Percepts of scheme `s` (0: VC, 1: VM) that matched no robot, in view or not: what
  /// PerceptOracle's false_positive_rate (phantoms per cycle) imitates.
  [[nodiscard]] long unmatchedPercepts(std::size_t s) const { return unmatched_[s]; }

 private:
  [[nodiscard]] bool matches(const ImageObstacle& p, const GroundTruthObstacle& o) const;
  std::vector<double> edges_;
  CameraRateGates gates_;
  std::vector<CameraRateCell> cells_;
  long cycles_ = 0;
  std::array<long, 2> unmatched_{};
};

}  // namespace cuefusion::app
