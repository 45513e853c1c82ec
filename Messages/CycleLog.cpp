#include "Messages/CycleLog.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "Framework/Error.h"
#include "Messages/Converters.h"
#include "Representations/Behavior/ActivationGraph.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Sim2D/GroundTruth.h"

namespace cuefusion {

std::string inputsChannel(int robot_id) { return "CUEFUSION_INPUTS_" + std::to_string(robot_id); }
std::string walkChannel(int robot_id) { return "CUEFUSION_WALK_" + std::to_string(robot_id); }
std::string parametersChannel(int robot_id) {
  return "CUEFUSION_PARAMETERS_" + std::to_string(robot_id);
}
std::string truthChannel(int robot_id) { return "CUEFUSION_TRUTH_" + std::to_string(robot_id); }
std::string behaviorChannel(int robot_id) {
  return "CUEFUSION_BEHAVIOR_" + std::to_string(robot_id);
}

CycleLogWriter::CycleLogWriter(const std::string& path)
    : file_(std::make_unique<lcm::LogFile>(path, "w")), path_(path) {
  if (!file_->good()) throw Error(path + ": cannot open log file for writing");
}

template <class Message>
void CycleLogWriter::write(const std::string& channel, const Message& message, double time_s) {
  const int size = message.getEncodedSize();
  std::vector<char> buffer(static_cast<std::size_t>(size));
  if (message.encode(buffer.data(), 0, size) != size)
    throw Error(path_ + ": cannot encode message for " + channel);
  lcm::LogEvent event{};
  event.timestamp = static_cast<int64_t>(std::llround(time_s * 1e6));
  event.channel = channel;
  event.datalen = size;
  event.data = buffer.data();
  if (file_->writeEvent(&event) != 0) throw Error(path_ + ": write failed");
}

void CycleLogWriter::writeParameters(int robot_id, const Cognition& cognition, double time_s) {
  for (const auto& [module, yaml] : cognition.effectiveParameters()) {
    cuefusion_msgs::ModuleParameters m;
    m.robot_id = robot_id;
    m.module = module;
    m.yaml = yaml;
    write(parametersChannel(robot_id), m, time_s);
  }
}

void CycleLogWriter::writeInputs(int robot_id, Blackboard& blackboard) {
  const double time_s = blackboard.get<FrameInfo>().time_s;
  if (blackboard.get<GroundTruth>().valid)
    write(truthChannel(robot_id), makeSimTruth(robot_id, blackboard), time_s);
  write(inputsChannel(robot_id), makeFrameInputs(robot_id, blackboard, ImageFormat::png), time_s);
}

void CycleLogWriter::writeCycleInputs(int robot_id, Cognition& cognition) {
  Blackboard& blackboard = cognition.blackboard();
  if (robots_with_parameters_.insert(robot_id).second)
    writeParameters(robot_id, cognition, blackboard.get<FrameInfo>().time_s);
  writeInputs(robot_id, blackboard);
}

void CycleLogWriter::writeOutputs(int robot_id, Blackboard& blackboard) {
  const double time_s = blackboard.get<FrameInfo>().time_s;
  write(walkChannel(robot_id), makeWalkCommand(robot_id, blackboard), time_s);
  if (!blackboard.get<ActivationGraph>().options.empty())
    write(behaviorChannel(robot_id), makeBehaviorActivation(robot_id, blackboard), time_s);
}

CycleLogReader::CycleLogReader(const std::string& path)
    : file_(std::make_unique<lcm::LogFile>(path, "r")) {
  if (!file_->good()) throw Error(path + ": cannot open log file for reading");
}

namespace {
template <class Message>
std::optional<CycleLogEvent> decode(const lcm::LogEvent& event) {
  Message m;
  if (m.decode(event.data, 0, event.datalen) != event.datalen) return std::nullopt;
  return CycleLogEvent{std::move(m)};
}
}  // namespace

std::optional<CycleLogEvent> CycleLogReader::next() {
  while (const lcm::LogEvent* event = file_->readNextEvent()) {
    ++events_;
    end_of_last_event_ = std::ftell(file_->getFilePtr());
    std::optional<CycleLogEvent> decoded;
    const std::string& channel = event->channel;
    if (channel.rfind("CUEFUSION_INPUTS_", 0) == 0) {
      decoded = decode<cuefusion_msgs::FrameInputs>(*event);
    } else if (channel.rfind("CUEFUSION_WALK_", 0) == 0) {
      decoded = decode<cuefusion_msgs::WalkCommand>(*event);
    } else if (channel.rfind("CUEFUSION_PARAMETERS_", 0) == 0) {
      decoded = decode<cuefusion_msgs::ModuleParameters>(*event);
    } else if (channel.rfind("CUEFUSION_TRUTH_", 0) == 0) {
      decoded = decode<cuefusion_msgs::SimTruth>(*event);
    } else if (channel.rfind("CUEFUSION_BEHAVIOR_", 0) == 0) {
      decoded = decode<cuefusion_msgs::BehaviorActivation>(*event);
    } else {
      continue;
    }
    if (decoded) return decoded;
    ++undecodable_;
  }
  // LCM stops at the first incomplete or unsynchronised event; what follows is not read.
  FILE* f = file_->getFilePtr();
  if (std::fseek(f, 0, SEEK_END) == 0) trailing_bytes_ = std::ftell(f) - end_of_last_event_;
  return std::nullopt;
}

}  // namespace cuefusion
