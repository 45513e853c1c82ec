#pragma once
#include "Framework/Module.h"
#include "Modules/Motion/PotentialField/PotentialFieldNavigator.h"
#include "Modules/Motion/PotentialField/PotentialFieldParameters.h"
#include "Representations/Behavior/MotionRequest.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/KnownFieldStructure.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Motion/WalkRequest.h"

namespace cuefusion {

/// Turns the MotionRequest's field target into a WalkRequest by artificial potential fields
/// over the tracked obstacles (paper §4.3), within the walking engine's limits.
class PotentialFieldWalker : public Module<PotentialFieldParameters> {
 public:
  Requires<FrameInfo> frame{this};
  Requires<MotionRequest> motion{this};
  Requires<RobotPose> pose{this};
  Requires<KnownFieldStructure> field{this};
  Requires<TrackedObstacles> obstacles{this};
  Provides<WalkRequest> walk{this};

  void update(WalkRequest& out);

  /// The navigator's state (committed sides, escapes) for tests and tools.
  [[nodiscard]] const PotentialFieldNavigator& navigator() const { return navigator_; }
  /// What the last update decided.
  [[nodiscard]] const NavigationStep& lastStep() const { return last_step_; }
  /// Cycles without a valid pose or with a non-finite target (the robot stood instead).
  [[nodiscard]] long invalidInputCycles() const { return invalid_input_cycles_; }

 private:
  /// Appends the carpet edges near the robot as still obstacles (ids -1 to -4).
  void addBoundary();
  /// Appends the goal posts and net sides near the robot as still obstacles (ids -5 to -14).
  void addGoals();
  /// A still obstacle (robot-sized, as every field obstacle) whose edge nearest the robot is
  /// `surface` (field frame).
  void addStillSurface(int id, const Eigen::Vector2d& surface);

  PotentialFieldNavigator navigator_;
  NavigationStep last_step_;
  std::vector<FieldObstacle> field_obstacles_;
  long invalid_input_cycles_ = 0;
};

}  // namespace cuefusion
