#pragma once
#include "Representations/Motion/WalkRequest.h"
#include "Sim2D/Scenario/ScenarioConfig.h"

namespace cuefusion::sim2d {

/// The omnidirectional walk: commanded speeds are clipped to the limits, and the actual body
/// velocity follows them with bounded acceleration.
class WalkModel {
 public:
  explicit WalkModel(const WalkLimits& limits) : limits_(limits) {}

  /// The request clipped to the speed limits (robot frame).
  [[nodiscard]] WalkRequest clip(const WalkRequest& request) const;
  /// Moves the current velocity towards the clipped request for dt_s; returns it.
  const WalkRequest& step(const WalkRequest& request, double dt_s);
  [[nodiscard]] const WalkRequest& velocity() const { return velocity_; }
  /// Stops at once (a robot placed by hand).
  void reset() { velocity_ = {}; }

 private:
  WalkLimits limits_;
  WalkRequest velocity_;
};

}  // namespace cuefusion::sim2d
