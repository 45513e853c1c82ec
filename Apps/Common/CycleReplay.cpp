#include "Apps/Common/CycleReplay.h"

#include <algorithm>

#include "Framework/Cognition.h"
#include "Messages/Converters.h"
#include "Messages/CycleLog.h"
#include "Representations/Behavior/ActivationGraph.h"

namespace cuefusion::app {
namespace {

bool sameCommand(const cuefusion_msgs::WalkCommand& a, const cuefusion_msgs::WalkCommand& b) {
  return a.vx_mps == b.vx_mps && a.vy_mps == b.vy_mps && a.omega_radps == b.omega_radps &&
         a.head_yaw_rad == b.head_yaw_rad && a.head_pitch_rad == b.head_pitch_rad;
}

/// The logged activation record is the one on the blackboard, option by option and exactly.
bool sameActivation(const cuefusion_msgs::BehaviorActivation& logged, const ActivationGraph& now) {
  if (logged.options.size() != now.options.size()) return false;
  for (std::size_t i = 0; i < now.options.size(); ++i) {
    const auto& a = logged.options[i];
    const ActiveOption& b = now.options[i];
    if (a.option != b.option || a.state != b.state || a.depth != b.depth ||
        a.option_time_s != b.option_time_s || a.state_time_s != b.state_time_s)
      return false;
  }
  return true;
}

}  // namespace

ReplayResult replayCycleLog(const std::string& path, const ConfigPaths& paths, int robot_id) {
  Cognition cognition(paths, robot_id);
  Blackboard& blackboard = cognition.blackboard();
  CycleLogReader reader(path);
  ReplayResult result;
  const auto effective = cognition.effectiveParameters();
  bool have_output = false;
  bool have_activation = false;
  cuefusion_msgs::WalkCommand replayed{};
  // The truth logged for the next inputs (Sim2D's oracle modules read it); none: invalid.
  std::optional<cuefusion_msgs::SimTruth> truth;
  while (auto event = reader.next()) {
    if (const auto* in = std::get_if<cuefusion_msgs::FrameInputs>(&*event)) {
      if (in->robot_id != robot_id) continue;
      if (!applyFrameInputs(*in, blackboard)) ++result.bad_inputs;
      applyCycleTruth(truth, in->cycle, blackboard);
      truth.reset();
      cognition.runCycle();
      replayed = makeWalkCommand(robot_id, blackboard);
      have_output = true;
      have_activation = true;
      ++result.cycles;
    } else if (const auto* logged_truth = std::get_if<cuefusion_msgs::SimTruth>(&*event)) {
      if (logged_truth->robot_id == robot_id) truth = *logged_truth;
    } else if (const auto* parameters = std::get_if<cuefusion_msgs::ModuleParameters>(&*event)) {
      if (parameters->robot_id != robot_id) continue;
      if (std::find(effective.begin(), effective.end(),
                    std::pair{parameters->module, parameters->yaml}) == effective.end())
        result.modules_with_other_parameters.push_back(parameters->module);
    } else if (const auto* walk = std::get_if<cuefusion_msgs::WalkCommand>(&*event)) {
      if (walk->robot_id != robot_id || !have_output) continue;
      ++result.compared;
      if (!sameCommand(*walk, replayed)) {
        ++result.mismatches;
        if (!result.first_mismatch_cycle) result.first_mismatch_cycle = walk->cycle;
      }
      have_output = false;
    } else if (const auto* activation = std::get_if<cuefusion_msgs::BehaviorActivation>(&*event)) {
      if (activation->robot_id != robot_id || !have_activation) continue;
      ++result.activations_compared;
      if (!sameActivation(*activation, blackboard.get<ActivationGraph>()))
        ++result.activation_mismatches;
      have_activation = false;
    }
  }
  result.events = reader.events();
  result.undecodable_events = reader.undecodable();
  result.trailing_bytes = reader.trailingBytes();
  return result;
}

}  // namespace cuefusion::app
