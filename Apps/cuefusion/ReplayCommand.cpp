// cuefusion replay: reruns one robot's modules on the inputs of a cycle log and compares the
// motion output with the logged one (deterministic replay).
#include <iostream>
#include <nlohmann/json.hpp>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Apps/Common/CycleReplay.h"

namespace cuefusion::app {
namespace {

int runReplay(const std::vector<std::string>& argv) {
  Arguments args("replay",
                 "Rerun a robot's modules on the sensor inputs of a cycle log (LCM log file) and\n"
                 "compare every cycle's WalkRequest/HeadRequest with the logged one. Give the\n"
                 "configuration the log was written with (sim/demo --scenario NAME: the same\n"
                 "--scenario); a module whose logged parameters differ is named on stderr.");
  args.positional("LOG", "the cycle log (written by `cuefusion sim --log FILE` or `demo --log`)")
      .standard()
      .option("scenario", "NAME", "scenario whose modules.yaml and parameters to use")
      .option("robot", "ID", "which robot's events to replay", "0")
      .option("robot-config", "NAME", "Robots/<NAME> configuration to apply");
  if (!args.parse(argv)) return 0;
  const int robot = args.getInt("robot");
  const std::string log = args.get("LOG");
  const ConfigPaths paths{args.get("config"), args.has("scenario") ? args.get("scenario") : "",
                          args.has("robot-config") ? args.get("robot-config") : ""};
  const ReplayResult r = replayCycleLog(log, paths, robot);
  // Why nothing was compared, or what was not read, on stderr whatever the output format.
  if (r.cycles == 0)
    std::cerr << "replay: " << log << ": no inputs of robot " << robot << " in " << r.events
              << " complete LCM events (not a cycle log, or another robot's)\n";
  if (r.trailing_bytes > 0)
    std::cerr << "replay: " << log << ": the last " << r.trailing_bytes
              << " bytes are no complete LCM event (a log cut off?); replayed up to there\n";
  if (!r.modules_with_other_parameters.empty()) {
    std::cerr << "replay: " << log << ": the log's parameters of";
    for (const auto& module : r.modules_with_other_parameters) std::cerr << " " << module;
    std::cerr << " are not this configuration's (--scenario, --robot-config?); outputs may "
                 "differ for that reason\n";
  }
  if (args.has("json")) {
    nlohmann::json j{{"cycles", r.cycles},
                     {"compared", r.compared},
                     {"mismatches", r.mismatches},
                     {"identical", r.identical()},
                     {"activations_compared", r.activations_compared},
                     {"activation_mismatches", r.activation_mismatches},
                     {"bad_inputs", r.bad_inputs},
                     {"events", r.events},
                     {"undecodable_events", r.undecodable_events},
                     {"trailing_bytes", r.trailing_bytes},
                     {"modules_with_other_parameters", r.modules_with_other_parameters}};
    j["first_mismatch_cycle"] =
        r.first_mismatch_cycle ? nlohmann::json(*r.first_mismatch_cycle) : nullptr;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "replayed " << r.cycles << " cycles of robot " << robot << "; compared "
              << r.compared << " outputs: " << r.mismatches << " differ";
    if (r.first_mismatch_cycle) std::cout << " (first at cycle " << *r.first_mismatch_cycle << ")";
    std::cout << "; " << r.activation_mismatches << " of " << r.activations_compared
              << " activation records differ\n";
    if (r.bad_inputs > 0 || r.undecodable_events > 0)
      std::cout << r.bad_inputs << " inputs not intact (image or game state), "
                << r.undecodable_events << " undecodable events skipped\n";
  }
  return r.identical() ? 0 : 1;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(Replay, "replay", "rerun a robot's modules on a cycle log and compare outputs",
                  cuefusion::app::runReplay)
