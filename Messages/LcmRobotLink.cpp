#include "Messages/LcmRobotLink.h"

#include <chrono>
#include <fstream>

#include "Messages/Converters.h"
#include "Messages/CycleLog.h"

namespace cuefusion {

std::optional<long> udpReceiveBufferLimitBytes() {
  std::ifstream file("/proc/sys/net/core/rmem_max");
  long bytes = 0;
  if (file >> bytes) return bytes;
  return std::nullopt;
}

LcmRobotServer::LcmRobotServer(lcm::LCM& lcm, Cognition& cognition, int robot_id)
    : lcm_(lcm), cognition_(cognition), robot_id_(robot_id) {
  subscription_ = lcm_subscribe(lcm_.getUnderlyingLCM(), inputsChannel(robot_id).c_str(),
                                &LcmRobotServer::onInputs, this);
  truth_subscription_ = lcm_subscribe(lcm_.getUnderlyingLCM(), truthChannel(robot_id).c_str(),
                                      &LcmRobotServer::onTruth, this);
}

LcmRobotServer::~LcmRobotServer() {
  lcm_unsubscribe(lcm_.getUnderlyingLCM(), truth_subscription_);
  lcm_unsubscribe(lcm_.getUnderlyingLCM(), subscription_);
}

void LcmRobotServer::onTruth(const lcm_recv_buf_t* buffer, const char* /*channel*/, void* self) {
  auto& server = *static_cast<LcmRobotServer*>(self);
  cuefusion_msgs::SimTruth message;
  if (message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) < 0) return;
  if (message.robot_id == server.robot_id_) server.truth_ = std::move(message);
}

void LcmRobotServer::onInputs(const lcm_recv_buf_t* buffer, const char* /*channel*/, void* self) {
  auto& server = *static_cast<LcmRobotServer*>(self);
  cuefusion_msgs::FrameInputs message;
  if (message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) < 0) {
    ++server.bad_inputs_;
    return;
  }
  if (message.robot_id != server.robot_id_) return;
  ++server.handled_;
  if (server.last_cycle_ == message.cycle) {
    ++server.repeated_inputs_;
    server.lcm_.publish(walkChannel(server.robot_id_), &server.last_answer_);
    return;
  }
  Blackboard& blackboard = server.cognition_.blackboard();
  if (!applyFrameInputs(message, blackboard)) ++server.bad_inputs_;
  if (applyCycleTruth(server.truth_, message.cycle, blackboard)) ++server.cycles_with_truth_;
  server.truth_.reset();
  if (server.log_ != nullptr) server.log_->writeCycleInputs(server.robot_id_, server.cognition_);
  server.cognition_.runCycle();
  if (server.log_ != nullptr) server.log_->writeOutputs(server.robot_id_, blackboard);
  server.last_cycle_ = message.cycle;
  server.last_answer_ = makeWalkCommand(server.robot_id_, blackboard);
  server.lcm_.publish(walkChannel(server.robot_id_), &server.last_answer_);
  ++server.cycles_;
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
    const cuefusion_msgs::FrameInputs& inputs, int timeout_ms,
    const cuefusion_msgs::SimTruth* truth) {
  last_.reset();
  // One socket sends both, the truth first, so the robot side has it when the inputs arrive.
  if (truth != nullptr) lcm_.publish(truthChannel(robot_id_), truth);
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
