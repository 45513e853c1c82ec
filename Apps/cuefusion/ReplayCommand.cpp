// cuefusion replay: reruns one robot's modules on the inputs of a cycle log and compares the
// motion output with the logged one (deterministic replay).
#include <iostream>
#include <nlohmann/json.hpp>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Framework/Cognition.h"
#include "Messages/Converters.h"
#include "Messages/CycleLog.h"

namespace cuefusion::app {
namespace {

bool sameCommand(const cuefusion_msgs::WalkCommand& a, const cuefusion_msgs::WalkCommand& b) {
  return a.vx_mps == b.vx_mps && a.vy_mps == b.vy_mps && a.omega_radps == b.omega_radps &&
         a.head_yaw_rad == b.head_yaw_rad && a.head_pitch_rad == b.head_pitch_rad;
}

int runReplay(const std::vector<std::string>& argv) {
  Arguments args("replay",
                 "Rerun a robot's modules on the sensor inputs of a cycle log (LCM log file) and\n"
                 "compare every cycle's WalkRequest/HeadRequest with the logged one.");
  args.positional("LOG", "the cycle log (written by `cuefusion sim --log FILE`)")
      .standard()
      .option("scenario", "NAME", "scenario whose modules.yaml and parameters to use")
      .option("robot", "ID", "which robot's events to replay", "0")
      .option("robot-config", "NAME", "Robots/<NAME> configuration to apply");
  if (!args.parse(argv)) return 0;
  const int robot = args.getInt("robot");
  const ConfigPaths paths{args.get("config"), args.has("scenario") ? args.get("scenario") : "",
                          args.has("robot-config") ? args.get("robot-config") : ""};
  Cognition cognition(paths, robot);
  CycleLogReader reader(args.get("LOG"));
  long cycles = 0;
  long compared = 0;
  long mismatches = 0;
  long bad_inputs = 0;
  std::optional<long> first_mismatch;
  bool have_output = false;
  cuefusion_msgs::WalkCommand replayed{};
  while (auto event = reader.next()) {
    if (const auto* in = std::get_if<cuefusion_msgs::FrameInputs>(&*event)) {
      if (in->robot_id != robot) continue;
      if (!applyFrameInputs(*in, cognition.blackboard())) ++bad_inputs;
      cognition.runCycle();
      replayed = makeWalkCommand(robot, cognition.blackboard());
      have_output = true;
      ++cycles;
    } else if (const auto* walk = std::get_if<cuefusion_msgs::WalkCommand>(&*event)) {
      if (walk->robot_id != robot || !have_output) continue;
      ++compared;
      if (!sameCommand(*walk, replayed)) {
        ++mismatches;
        if (!first_mismatch) first_mismatch = walk->cycle;
      }
      have_output = false;
    }
  }
  const bool identical = mismatches == 0 && compared > 0;
  if (args.has("json")) {
    nlohmann::json j{{"cycles", cycles},
                     {"compared", compared},
                     {"mismatches", mismatches},
                     {"identical", identical},
                     {"bad_inputs", bad_inputs},
                     {"undecodable_events", reader.undecodable()}};
    j["first_mismatch_cycle"] = first_mismatch ? nlohmann::json(*first_mismatch) : nullptr;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "replayed " << cycles << " cycles of robot " << robot << "; compared "
              << compared << " outputs: " << mismatches << " differ";
    if (first_mismatch) std::cout << " (first at cycle " << *first_mismatch << ")";
    std::cout << "\n";
    if (bad_inputs > 0 || reader.undecodable() > 0)
      std::cout << bad_inputs << " inputs with a bad image, " << reader.undecodable()
                << " undecodable events skipped\n";
  }
  return identical ? 0 : 1;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(Replay, "replay", "rerun a robot's modules on a cycle log and compare outputs",
                  cuefusion::app::runReplay)
