#pragma once
// Conversions between a robot's boundary representations and their LCM messages.

#include <cstdint>
#include <optional>

#include <cuefusion_msgs/BehaviorActivation.hpp>
#include <cuefusion_msgs/FrameInputs.hpp>
#include <cuefusion_msgs/SimTruth.hpp>
#include <cuefusion_msgs/WalkCommand.hpp>

#include "Framework/Blackboard.h"

namespace cuefusion {

/// How FrameInputs carries the image: raw BGR (process boundary) or PNG (logs, lossless).
enum class ImageFormat { raw, png };

/// The cycle's sensor inputs (FrameInfo, CameraImage, CameraInfo, JointAngles, SonarData,
/// OdometryData, GameState) read from a blackboard.
cuefusion_msgs::FrameInputs makeFrameInputs(int robot_id, Blackboard& blackboard,
                                            ImageFormat format = ImageFormat::raw);

/// Writes a FrameInputs message into a blackboard's boundary representations, and returns
/// false when part of it did not arrive intact: an image that does not decode, does not match
/// its width and height, or has an unknown image_format becomes an empty image; a game state
/// outside GameState::State becomes `initial` (the robot stands). The rest still arrives.
bool applyFrameInputs(const cuefusion_msgs::FrameInputs& message, Blackboard& blackboard);

/// The cycle's activation record (ActivationGraph) read from a blackboard.
cuefusion_msgs::BehaviorActivation makeBehaviorActivation(int robot_id, Blackboard& blackboard);

/// The simulator's truth on a blackboard (GroundTruth) as a message.
cuefusion_msgs::SimTruth makeSimTruth(int robot_id, Blackboard& blackboard);

/// Writes a SimTruth message into the blackboard's GroundTruth.
void applySimTruth(const cuefusion_msgs::SimTruth& message, Blackboard& blackboard);

/// The truth for the inputs of `cycle`: `truth` when it is that cycle's, otherwise an invalid
/// GroundTruth (never a stale one). Returns whether the truth was applied.
bool applyCycleTruth(const std::optional<cuefusion_msgs::SimTruth>& truth, std::int64_t cycle,
                     Blackboard& blackboard);

/// The cycle's motion output (WalkRequest, HeadRequest) read from a blackboard.
cuefusion_msgs::WalkCommand makeWalkCommand(int robot_id, Blackboard& blackboard);

/// Writes a WalkCommand into the blackboard's WalkRequest and HeadRequest.
void applyWalkCommand(const cuefusion_msgs::WalkCommand& message, Blackboard& blackboard);

}  // namespace cuefusion
