#pragma once
// Built-in motion patterns of robots that do not run their own cognition (moving obstacles),
// and go_to_target, the stand-in for robot 0 until the safe-navigation modules drive it.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>

#include "Representations/Motion/HeadRequest.h"
#include "Representations/Motion/WalkRequest.h"
#include "Representations/Pose2D.h"
#include "Sim2D/Scenario/ScenarioConfig.h"

namespace cuefusion::sim2d {

/// What a controller sees: simulator truth (controllers are not perception).
struct ControllerInput {
  double time_s = 0.0;
  Pose2D pose;                                                ///< field frame
  Eigen::Vector2d carpet_half_m = Eigen::Vector2d(5.2, 3.7);  ///< walls' inner half extents
};

/// What a controller commands.
struct ControllerOutput {
  WalkRequest walk;
  HeadRequest head;
  std::optional<Pose2D> teleport;  ///< place the robot here now (scripted teleport)
};

/// A robot's built-in motion controller, called once per cognition cycle.
class MotionController {
 public:
  virtual ~MotionController() = default;
  virtual ControllerOutput update(const ControllerInput& input) = 0;
};

/// The controller for robot settings (nullptr for type "cognition").
std::unique_ptr<MotionController> makeController(const RobotSettings& robot,
                                                 const WalkLimits& limits, std::mt19937_64 rng);

/// Walk command towards a point: turn to face it, walk forward when roughly facing it
/// (omnidirectional adds the sideways component). Zero inside `tolerance_m`.
WalkRequest walkTowards(const Pose2D& pose, const Eigen::Vector2d& target_m, double speed_mps,
                        double tolerance_m, bool omnidirectional, const WalkLimits& limits);

}  // namespace cuefusion::sim2d
