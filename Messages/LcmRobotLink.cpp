#include "Messages/LcmRobotLink.h"

#include <chrono>

#include "Messages/Converters.h"
#include "Messages/CycleLog.h"

namespace cuefusion {

LcmRobotServer::LcmRobotServer(lcm::LCM& lcm, Cognition& cognition, int robot_id)
    : lcm_(lcm), cognition_(cognition), robot_id_(robot_id) {
  subscription_ = lcm_subscribe(lcm_.getUnderlyingLCM(), inputsChannel(robot_id).c_str(),
                                &LcmRobotServer::onInputs, this);
}

LcmRobotServer::~LcmRobotServer() { lcm_unsubscribe(lcm_.getUnderlyingLCM(), subscription_); }

void LcmRobotServer::onInputs(const lcm_recv_buf_t* buffer, const char* /*channel*/, void* self) {
  auto& server = *static_cast<LcmRobotServer*>(self);
  cuefusion_msgs::FrameInputs message;
  if (message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) < 0) {
    ++server.bad_inputs_;
    return;
  }
  if (message.robot_id != server.robot_id_) return;
  if (!applyFrameInputs(message, server.cognition_.blackboard())) ++server.bad_inputs_;
  server.cognition_.runCycle();
  const auto answer = makeWalkCommand(server.robot_id_, server.cognition_.blackboard());
  server.lcm_.publish(walkChannel(server.robot_id_), &answer);
  ++server.cycles_;
  ++server.handled_;
}

int LcmRobotServer::handle(int timeout_ms) {
  handled_ = 0;
  lcm_.handleTimeout(timeout_ms);
  return handled_;
}

LcmRobotClient::LcmRobotClient(lcm::LCM& lcm, int robot_id) : lcm_(lcm), robot_id_(robot_id) {
  subscription_ = lcm_subscribe(lcm_.getUnderlyingLCM(), walkChannel(robot_id).c_str(),
                                &LcmRobotClient::onWalk, this);
}

LcmRobotClient::~LcmRobotClient() { lcm_unsubscribe(lcm_.getUnderlyingLCM(), subscription_); }

void LcmRobotClient::onWalk(const lcm_recv_buf_t* buffer, const char* /*channel*/, void* self) {
  auto& client = *static_cast<LcmRobotClient*>(self);
  cuefusion_msgs::WalkCommand message;
  if (message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) < 0) {
    ++client.bad_answers_;
    return;
  }
  if (message.robot_id == client.robot_id_) client.last_ = message;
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
