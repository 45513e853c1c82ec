#pragma once
#include <random>

#include "Representations/Pose2D.h"
#include "Sim2D/Scenario/ScenarioConfig.h"

namespace cuefusion::sim2d {

/// Accumulates a robot's odometry from its true displacement per physics step, with
/// systematic and random drift; with all noise zero it is the true displacement.
class OdometrySimulator {
 public:
  OdometrySimulator(const OdometryNoise& noise, std::mt19937_64 rng)
      : noise_(noise), rng_(std::move(rng)) {}

  /// Adds the step from true pose `before` to `after` (field frame).
  void addStep(const Pose2D& before, const Pose2D& after);
  [[nodiscard]] const Pose2D& pose() const { return pose_; }

 private:
  double gaussian(double sigma);
  OdometryNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};  ///< kept: it caches its second value
  Pose2D pose_;
};

}  // namespace cuefusion::sim2d
