#include "Sim2D/Robot/WalkModel.h"

#include <algorithm>
#include <cmath>

namespace cuefusion::sim2d {

namespace {
double approach(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}
double finiteOrZero(double v) { return std::isfinite(v) ? v : 0.0; }
}  // namespace

WalkRequest WalkModel::clip(const WalkRequest& request) const {
  // A NaN or infinite command (a broken walker) is treated as "stop" rather than propagated.
  return {
      std::clamp(finiteOrZero(request.vx_mps), -limits_.max_backward_mps, limits_.max_forward_mps),
      std::clamp(finiteOrZero(request.vy_mps), -limits_.max_sideways_mps, limits_.max_sideways_mps),
      std::clamp(finiteOrZero(request.omega_radps), -limits_.max_turn_radps,
                 limits_.max_turn_radps)};
}

const WalkRequest& WalkModel::step(const WalkRequest& request, double dt_s) {
  const WalkRequest target = clip(request);
  velocity_.vx_mps =
      approach(velocity_.vx_mps, target.vx_mps, limits_.max_forward_accel_mps2 * dt_s);
  velocity_.vy_mps =
      approach(velocity_.vy_mps, target.vy_mps, limits_.max_sideways_accel_mps2 * dt_s);
  velocity_.omega_radps =
      approach(velocity_.omega_radps, target.omega_radps, limits_.max_turn_accel_radps2 * dt_s);
  return velocity_;
}

}  // namespace cuefusion::sim2d
