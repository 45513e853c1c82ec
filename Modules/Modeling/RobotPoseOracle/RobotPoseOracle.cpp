#include "Modules/Modeling/RobotPoseOracle/RobotPoseOracle.h"

#include <cmath>

#include "Framework/Math/Pose2DMath.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void RobotPoseOracle::start(const ModuleContext& context) {
  // Each robot gets its own noise stream, reproducible from the configured seed.
  std::seed_seq seq{static_cast<std::uint64_t>(params.seed),
                    static_cast<std::uint64_t>(context.robot_id)};
  rng_.seed(seq);
}

void RobotPoseOracle::update(RobotPose& out) {
  out = RobotPose{};
  const Pose2D& truePose = truth->robot_pose;
  if (!truth->valid || !truePose.translation_m.allFinite() ||
      !std::isfinite(truePose.rotation_rad)) {
    ++invalid_truth_cycles_;
    return;
  }
  std::normal_distribution<double> unitNoise(0.0, 1.0);
  // Draw all three every cycle so the stream does not depend on which noise is zero.
  const double ex = unitNoise(rng_), ey = unitNoise(rng_), er = unitNoise(rng_);
  out.pose.translation_m =
      truePose.translation_m + Eigen::Vector2d(ex, ey) * params.position_noise_m;
  out.pose.rotation_rad = normalizeAngle(truePose.rotation_rad + er * params.rotation_noise_rad);
  out.deviation_m = params.position_noise_m * std::sqrt(2.0);
  out.valid = true;
}

CUEFUSION_MODULE(RobotPoseOracle, "Modeling")

}  // namespace cuefusion
