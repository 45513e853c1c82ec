#pragma once
#include "Representations/Behavior/BehaviorStatus.h"
#include "Representations/Behavior/MotionRequest.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Motion/HeadRequest.h"

namespace cuefusion {

/// What the options read and write this cycle (bound by the behaviour module).
struct BehaviorWorld {
  const FrameInfo* frame = nullptr;
  const RobotPose* pose = nullptr;
  const TrackedObstacles* obstacles = nullptr;
  MotionRequest* motion = nullptr;
  HeadRequest* head = nullptr;
  BehaviorStatus* status = nullptr;
};

}  // namespace cuefusion
