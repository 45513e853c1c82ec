#pragma once
// A robot's cognition across a process boundary: the sensor side publishes each cycle's
// FrameInputs and waits for the WalkCommand of the same cycle; the robot side runs one cycle
// per FrameInputs it receives and answers.

#include <lcm/lcm-cpp.hpp>
#include <optional>

#include <cuefusion_msgs/FrameInputs.hpp>
#include <cuefusion_msgs/WalkCommand.hpp>

#include "Framework/Cognition.h"

namespace cuefusion {

/// The robot side: runs `cognition` on inputs for `robot_id` and publishes its motion output.
class LcmRobotServer {
 public:
  LcmRobotServer(lcm::LCM& lcm, Cognition& cognition, int robot_id);
  ~LcmRobotServer();
  LcmRobotServer(const LcmRobotServer&) = delete;
  LcmRobotServer& operator=(const LcmRobotServer&) = delete;
  /// Handles messages for up to timeout_ms; returns the number of cycles run.
  int handle(int timeout_ms);
  [[nodiscard]] long cycles() const { return cycles_; }
  [[nodiscard]] long badInputs() const { return bad_inputs_; }

 private:
  // Subscribed through LCM's C API with a static trampoline: lcm-cpp 1.3.1's subscription
  // templates read a wrong subscription object under AddressSanitizer (docs/architecture.md).
  static void onInputs(const lcm_recv_buf_t* buffer, const char* channel, void* self);
  lcm::LCM& lcm_;
  Cognition& cognition_;
  int robot_id_;
  lcm_subscription_t* subscription_ = nullptr;
  long cycles_ = 0;
  long bad_inputs_ = 0;
  int handled_ = 0;
};

/// The sensor side (simulator or robot adapter) of one remote robot.
class LcmRobotClient {
 public:
  LcmRobotClient(lcm::LCM& lcm, int robot_id);
  ~LcmRobotClient();
  LcmRobotClient(const LcmRobotClient&) = delete;
  LcmRobotClient& operator=(const LcmRobotClient&) = delete;
  /// Publishes inputs and waits up to timeout_ms for the answer of the same cycle; nothing on
  /// timeout (counted): the caller keeps the robot standing.
  std::optional<cuefusion_msgs::WalkCommand> exchange(const cuefusion_msgs::FrameInputs& inputs,
                                                      int timeout_ms);
  [[nodiscard]] long timeouts() const { return timeouts_; }
  /// Answers that did not decode as a WalkCommand.
  [[nodiscard]] long badAnswers() const { return bad_answers_; }

 private:
  static void onWalk(const lcm_recv_buf_t* buffer, const char* channel, void* self);
  lcm::LCM& lcm_;
  int robot_id_;
  lcm_subscription_t* subscription_ = nullptr;
  std::optional<cuefusion_msgs::WalkCommand> last_;
  long timeouts_ = 0;
  long bad_answers_ = 0;
};

}  // namespace cuefusion
