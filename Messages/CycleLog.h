#pragma once
// Cycle logs: LCM log files (readable by lcm-logplayer / lcm-spy) with each robot's effective
// parameters once, then per cycle its sensor inputs and its motion output. Event timestamps
// are simulated time in microseconds, so the same run writes the same bytes.

#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <variant>

#include <cuefusion_msgs/BehaviorActivation.hpp>
#include <cuefusion_msgs/FrameInputs.hpp>
#include <cuefusion_msgs/ModuleParameters.hpp>
#include <cuefusion_msgs/SimTruth.hpp>
#include <cuefusion_msgs/WalkCommand.hpp>

#include "Framework/Cognition.h"

namespace cuefusion {

/// The channel names of a robot's log events.
std::string inputsChannel(int robot_id);
std::string walkChannel(int robot_id);
std::string parametersChannel(int robot_id);
std::string truthChannel(int robot_id);
std::string behaviorChannel(int robot_id);

/// Writes a cycle log.
class CycleLogWriter {
 public:
  /// Opens (truncates) the file; throws Error when it cannot.
  explicit CycleLogWriter(const std::string& path);
  /// Each scheduled module's effective parameters.
  void writeParameters(int robot_id, const Cognition& cognition, double time_s);
  /// The boundary inputs now on the blackboard (before the cycle runs), the image as PNG; in
  /// Sim2D (a valid GroundTruth) the truth first, which the oracle modules read.
  void writeInputs(int robot_id, Blackboard& blackboard);
  /// A cognition's cycle inputs (writeInputs), preceded, the first time this robot is written,
  /// by its parameters (writeParameters), so a replay can check its configuration first.
  void writeCycleInputs(int robot_id, Cognition& cognition);
  /// The motion output now on the blackboard (after the cycle ran), and the cycle's activation
  /// record when a behaviour ran.
  void writeOutputs(int robot_id, Blackboard& blackboard);

 private:
  template <class Message>
  void write(const std::string& channel, const Message& message, double time_s);
  std::unique_ptr<lcm::LogFile> file_;
  std::string path_;
  std::set<int> robots_with_parameters_;
};

/// One decoded event of a cycle log.
using CycleLogEvent = std::variant<cuefusion_msgs::ModuleParameters, cuefusion_msgs::FrameInputs,
                                   cuefusion_msgs::WalkCommand, cuefusion_msgs::SimTruth,
                                   cuefusion_msgs::BehaviorActivation>;

/// Reads a cycle log event by event; events on other channels are skipped, events that do
/// not decode are counted and skipped. A log cut off mid-event (or followed by bytes that are no
/// event) is read up to its last complete event, and the bytes left are counted.
class CycleLogReader {
 public:
  explicit CycleLogReader(const std::string& path);
  std::optional<CycleLogEvent> next();
  /// Complete LCM events read so far, on any channel.
  [[nodiscard]] long events() const { return events_; }
  [[nodiscard]] long undecodable() const { return undecodable_; }
  /// Once next() returned nothing: the bytes after the last complete event (0 for a whole log).
  [[nodiscard]] long trailingBytes() const { return trailing_bytes_; }

 private:
  std::unique_ptr<lcm::LogFile> file_;
  long events_ = 0;
  long undecodable_ = 0;
  long end_of_last_event_ = 0;
  long trailing_bytes_ = 0;
};

}  // namespace cuefusion
