#include "Messages/LcmRobotLink.h"

#include <chrono>

#include "Messages/Converters.h"
#include "Messages/CycleLog.h"

namespace cuefusion {

LcmRobotServer::LcmRobotServer(lcm::LCM& lcm, Cognition& cognition, int robot_id)
    : lcm_(lcm), cognition_(cognition), robot_id_(robot_id) {
  subscription_ = lcm_.subscribe(inputsChannel(robot_id), &LcmRobotServer::onInputs, this);
}

LcmRobotServer::~LcmRobotServer() { lcm_.unsubscribe(subscription_); }

void LcmRobotServer::onInputs(const lcm::ReceiveBuffer* /*buffer*/,
                              const std::string& /*channel*/,
                              const cuefusion_msgs::FrameInputs* message) {
  if (message->robot_id != robot_id_) return;
  if (!applyFrameInputs(*message, cognition_.blackboard())) ++bad_inputs_;
  cognition_.runCycle();
  const auto answer = makeWalkCommand(robot_id_, cognition_.blackboard());
  lcm_.publish(walkChannel(robot_id_), &answer);
  ++cycles_;
  ++handled_;
}

int LcmRobotServer::handle(int timeout_ms) {
  handled_ = 0;
  lcm_.handleTimeout(timeout_ms);
  return handled_;
}

LcmRobotClient::LcmRobotClient(lcm::LCM& lcm, int robot_id) : lcm_(lcm), robot_id_(robot_id) {
  subscription_ = lcm_.subscribe(walkChannel(robot_id), &LcmRobotClient::onWalk, this);
}

LcmRobotClient::~LcmRobotClient() { lcm_.unsubscribe(subscription_); }

void LcmRobotClient::onWalk(const lcm::ReceiveBuffer* /*buffer*/, const std::string& /*channel*/,
                            const cuefusion_msgs::WalkCommand* message) {
  if (message->robot_id == robot_id_) last_ = *message;
}

std::optional<cuefusion_msgs::WalkCommand> LcmRobotClient::exchange(
    const cuefusion_msgs::FrameInputs& inputs, int timeout_ms) {
  last_.reset();
  lcm_.publish(inputsChannel(robot_id_), &inputs);
  // The wall clock only bounds how long the sensor side waits; it never reaches a module.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!(last_ && last_->cycle == inputs.cycle)) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0 || lcm_.handleTimeout(static_cast<int>(left)) < 0) {
      ++timeouts_;
      return std::nullopt;
    }
  }
  return last_;
}

}  // namespace cuefusion
