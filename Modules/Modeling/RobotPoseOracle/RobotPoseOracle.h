#pragma once
#include <random>

#include "Framework/Module.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion {

/// Parameters of RobotPoseOracle.
struct RobotPoseOracleParameters {
  double position_noise_m = 0.0;    ///< std dev of the Gaussian error per axis
  double rotation_noise_rad = 0.0;  ///< std dev of the Gaussian heading error
  int seed = 1;                     ///< noise seed (combined with the robot id)
  template <class V>
  void visit(V& v) {
    v("position_noise_m", position_noise_m);
    v("rotation_noise_rad", rotation_noise_rad);
    v("seed", seed);
  }
};

/// An oracle, not a self-locator: RobotPose from the simulator's ground truth plus seeded
/// Gaussian noise, until a real self-locator exists.
class RobotPoseOracle : public Module<RobotPoseOracleParameters> {
 public:
  Requires<GroundTruth> truth{this};
  Provides<RobotPose> pose{this};

  void start(const ModuleContext& context) override;
  void update(RobotPose& out);
  /// Cycles without valid ground truth (the pose was marked invalid).
  [[nodiscard]] long invalidTruthCycles() const { return invalid_truth_cycles_; }

 private:
  std::mt19937_64 rng_{1};
  long invalid_truth_cycles_ = 0;
};

}  // namespace cuefusion
