#pragma once
#include <random>

#include "Representations/Infrastructure/SonarData.h"
#include "Representations/Pose2D.h"
#include "Sim2D/Scenario/ScenarioConfig.h"
#include "Sim2D/World/PhysicsWorld.h"

namespace cuefusion::sim2d {

/// The two chest sonars: per sensor a fan of rays through the Box2D world (everything except
/// the robot itself and the ball, which is below the sensors), nearest hit, then noise,
/// dropouts and false echoes.
class SonarSimulator {
 public:
  SonarSimulator(const SonarSettings& settings, std::mt19937_64 rng)
      : settings_(settings), rng_(std::move(rng)) {}

  /// Readings for robot `robot_id` at `pose` (field frame).
  SonarData measure(const PhysicsWorld& world, int robot_id, const Pose2D& pose);
  /// The noiseless nearest hit of one cone (NaN: none within max range).
  [[nodiscard]] double trueRange(const PhysicsWorld& world, int robot_id, const Pose2D& pose,
                                 double axis_rad) const;

 private:
  double corrupt(double range_m);
  SonarSettings settings_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace cuefusion::sim2d
