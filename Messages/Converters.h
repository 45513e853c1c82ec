#pragma once
// Conversions between a robot's boundary representations and their LCM messages.

#include <cuefusion_msgs/FrameInputs.hpp>
#include <cuefusion_msgs/WalkCommand.hpp>

#include "Framework/Blackboard.h"

namespace cuefusion {

/// The cycle's sensor inputs (FrameInfo, CameraImage, CameraInfo, JointAngles, SonarData,
/// OdometryData) read from a blackboard.
cuefusion_msgs::FrameInputs makeFrameInputs(int robot_id, Blackboard& blackboard);

/// Writes a FrameInputs message into a blackboard's boundary representations. A message whose
/// image size does not match its width and height gets an empty image (and returns false).
bool applyFrameInputs(const cuefusion_msgs::FrameInputs& message, Blackboard& blackboard);

/// The cycle's motion output (WalkRequest, HeadRequest) read from a blackboard.
cuefusion_msgs::WalkCommand makeWalkCommand(int robot_id, Blackboard& blackboard);

/// Writes a WalkCommand into the blackboard's WalkRequest and HeadRequest.
void applyWalkCommand(const cuefusion_msgs::WalkCommand& message, Blackboard& blackboard);

}  // namespace cuefusion
