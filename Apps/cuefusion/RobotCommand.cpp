// cuefusion robot: one robot's cognition as its own process, fed over LCM.
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>
#include <optional>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Framework/Cognition.h"
#include "Messages/LcmRobotLink.h"

namespace cuefusion::app {
namespace {

int runRobot(const std::vector<std::string>& argv) {
  Arguments args("robot",
                 "Run one robot's cognition as a separate process: each FrameInputs message on\n"
                 "CUEFUSION_INPUTS_<ID> runs one cycle and is answered on CUEFUSION_WALK_<ID>.\n"
                 "Stops after --cycles cycles or when no input arrives for --idle-timeout s.");
  args.standard()
      .option("scenario", "NAME", "scenario whose modules and parameters to use")
      .option("robot", "ID", "robot id", "0")
      .option("robot-config", "NAME", "Robots/<NAME> configuration to apply")
      .option("lcm", "URL", "LCM provider (loopback only in tests)",
              "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304")
      .option("cycles", "N", "stop after N cycles (0: no limit)", "0")
      .option("log", "FILE", "write a cycle log of the cycles run, for `cuefusion replay`")
      .option("idle-timeout", "S", "stop after S seconds without input", "10");
  if (!args.parse(argv)) return 0;
  const int robot = args.getInt("robot");
  const int max_cycles = args.getInt("cycles");
  const double idle_s = args.getDouble("idle-timeout");
  const ConfigPaths paths{args.get("config"), args.has("scenario") ? args.get("scenario") : "",
                          args.has("robot-config") ? args.get("robot-config") : ""};
  Cognition cognition(paths, robot);
  lcm::LCM lcm(args.get("lcm"));
  if (!lcm.good()) throw Error("cannot open LCM provider '" + args.get("lcm") + "'");
  LcmRobotServer server(lcm, cognition, robot);
  std::optional<CycleLogWriter> log;
  if (args.has("log")) server.logTo(&log.emplace(args.get("log")));
  std::cerr << "robot " << robot << " ready on " << args.get("lcm") << "\n";
  if (const auto limit = udpReceiveBufferLimitBytes(); limit && *limit < kImageReceiveBufferBytes)
    std::cerr << "robot: WARNING: net.core.rmem_max is " << *limit
              << " bytes; inputs with 640x480 images (0.9 MB) will not arrive over udpm. "
                 "Raise it: sysctl -w net.core.rmem_max=4194304\n";
  double idle = 0.0;
  constexpr int kPollMs = 100;
  while ((max_cycles == 0 || server.cycles() < max_cycles) && idle < idle_s) {
    idle = server.handle(kPollMs) > 0 ? 0.0 : idle + kPollMs / 1000.0;
  }
  const nlohmann::json report{{"robot", robot},
                              {"cycles", server.cycles()},
                              {"cycles_with_truth", server.cyclesWithTruth()},
                              {"repeated_inputs", server.repeatedInputs()},
                              {"bad_inputs", server.badInputs()}};
  if (args.has("json")) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << "robot " << robot << ": ran " << server.cycles() << " cycles ("
              << server.cyclesWithTruth() << " with Sim2D's truth), " << server.badInputs()
              << " inputs not intact (image or game state)\n";
  }
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(Robot, "robot", "run one robot's cognition as a process fed over LCM",
                  cuefusion::app::runRobot)
