#pragma once
#include <algorithm>
#include <cmath>

#include "Representations/Motion/HeadRequest.h"
#include "Sim2D/Scenario/ScenarioConfig.h"

namespace cuefusion::sim2d {

/// Head yaw and pitch moving towards a HeadRequest within joint limits and speed.
class HeadModel {
 public:
  explicit HeadModel(const HeadLimits& limits) : limits_(limits) {}

  void step(const HeadRequest& request, double dt_s) {
    const double speed = std::isfinite(request.speed_radps)
                             ? std::clamp(request.speed_radps, 0.0, limits_.max_speed_radps)
                             : limits_.max_speed_radps;
    yaw_rad_ = approach(yaw_rad_,
                        target(request.yaw_rad, yaw_rad_, limits_.min_yaw_rad, limits_.max_yaw_rad),
                        speed * dt_s);
    pitch_rad_ = approach(
        pitch_rad_,
        target(request.pitch_rad, pitch_rad_, limits_.min_pitch_rad, limits_.max_pitch_rad),
        speed * dt_s);
  }
  /// Places the head at once (within limits).
  void set(double yaw_rad, double pitch_rad) {
    yaw_rad_ = std::clamp(yaw_rad, limits_.min_yaw_rad, limits_.max_yaw_rad);
    pitch_rad_ = std::clamp(pitch_rad, limits_.min_pitch_rad, limits_.max_pitch_rad);
  }
  [[nodiscard]] double yaw_rad() const { return yaw_rad_; }
  [[nodiscard]] double pitch_rad() const { return pitch_rad_; }

 private:
  /// A NaN request keeps the current angle.
  static double target(double requested, double current, double lo, double hi) {
    return std::isfinite(requested) ? std::clamp(requested, lo, hi) : current;
  }
  static double approach(double current, double goal, double max_change) {
    return current + std::clamp(goal - current, -max_change, max_change);
  }
  HeadLimits limits_;
  double yaw_rad_ = 0.0;
  double pitch_rad_ = 0.35;
};

}  // namespace cuefusion::sim2d
