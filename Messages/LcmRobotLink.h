#pragma once
// A robot's cognition across a process boundary: the sensor side publishes each cycle's
// FrameInputs (in Sim2D after the cycle's SimTruth, which the oracle modules read) and waits for
// the WalkCommand of the same cycle; the robot side runs one cycle per FrameInputs it receives
// and answers.

#include <lcm/lcm-cpp.hpp>
#include <optional>

#include <cuefusion_msgs/FrameInputs.hpp>
#include <cuefusion_msgs/SimTruth.hpp>
#include <cuefusion_msgs/WalkCommand.hpp>

#include "Framework/Cognition.h"
#include "Messages/CycleLog.h"

namespace cuefusion {

/// The kernel's cap on a UDP receive buffer (net.core.rmem_max), if readable. A udpm message
/// larger than the buffer (a raw 640x480 image is 0.9 MB) loses fragments and never arrives.
std::optional<long> udpReceiveBufferLimitBytes();
/// The receive buffer that FrameInputs with 640x480 images need (2 MB).
constexpr long kImageReceiveBufferBytes = 2L * 1024 * 1024;

/// The robot side: runs `cognition` on inputs for `robot_id` and publishes its motion output.
/// Inputs of the cycle it ran last are answered again without running (a sensor side that
/// resent them while the robot started); a SimTruth of the same cycle, if one came first, is
/// applied with the inputs, and without one GroundTruth is invalid.
class LcmRobotServer {
 public:
  LcmRobotServer(lcm::LCM& lcm, Cognition& cognition, int robot_id);
  ~LcmRobotServer();
  LcmRobotServer(const LcmRobotServer&) = delete;
  LcmRobotServer& operator=(const LcmRobotServer&) = delete;
  /// Handles messages for up to timeout_ms; returns the number of inputs handled.
  int handle(int timeout_ms);
  /// From now on every cycle run is also written to `log` (not owned; nullptr: none), as
  /// `sim --log` writes it: the parameters once, then each cycle's truth, inputs and outputs.
  void logTo(CycleLogWriter* log) { log_ = log; }
  [[nodiscard]] long cycles() const { return cycles_; }
  [[nodiscard]] long badInputs() const { return bad_inputs_; }
  /// Inputs answered again without running (the same cycle as the last one run).
  [[nodiscard]] long repeatedInputs() const { return repeated_inputs_; }
  /// Cycles run with a SimTruth (Sim2D's oracle modules had their truth).
  [[nodiscard]] long cyclesWithTruth() const { return cycles_with_truth_; }

 private:
  // Subscribed through LCM's C API with a static trampoline: lcm-cpp 1.3.1's subscription
  // templates read a wrong subscription object under AddressSanitizer (docs/architecture.md).
  static void onInputs(const lcm_recv_buf_t* buffer, const char* channel, void* self);
  static void onTruth(const lcm_recv_buf_t* buffer, const char* channel, void* self);
  lcm::LCM& lcm_;
  Cognition& cognition_;
  int robot_id_;
  lcm_subscription_t* subscription_ = nullptr;
  lcm_subscription_t* truth_subscription_ = nullptr;
  std::optional<cuefusion_msgs::SimTruth> truth_;
  CycleLogWriter* log_ = nullptr;
  std::optional<std::int64_t> last_cycle_;
  cuefusion_msgs::WalkCommand last_answer_{};
  long cycles_ = 0;
  long bad_inputs_ = 0;
  long repeated_inputs_ = 0;
  long cycles_with_truth_ = 0;
  int handled_ = 0;
};

/// The sensor side (simulator or robot adapter) of one remote robot.
class LcmRobotClient {
 public:
  LcmRobotClient(lcm::LCM& lcm, int robot_id);
  ~LcmRobotClient();
  LcmRobotClient(const LcmRobotClient&) = delete;
  LcmRobotClient& operator=(const LcmRobotClient&) = delete;
  /// Publishes the truth (if any) and the inputs, and waits up to timeout_ms for the answer of
  /// the same cycle; nothing on timeout (counted): the caller keeps the robot standing.
  std::optional<cuefusion_msgs::WalkCommand> exchange(
      const cuefusion_msgs::FrameInputs& inputs, int timeout_ms,
      const cuefusion_msgs::SimTruth* truth = nullptr);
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
