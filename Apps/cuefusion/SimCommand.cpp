// cuefusion sim: runs a Sim2D scenario headless and writes summary.json, topdown.png and
// optionally camera frames of robot 0 with their ground truth.
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Apps/Common/CycleLogObserver.h"
#include "Apps/Common/LcmRemoteCognition.h"
#include "Sim2D/Output/RunSummary.h"
#include "Sim2D/Output/TopDownView.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::app {
namespace {

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw Error("cannot write " + file.string());
}

std::string frameName(std::int64_t cycle) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(cycle));
  return name;
}

int runSim(const std::vector<std::string>& argv) {
  Arguments args("sim",
                 "Run a Sim2D scenario headless. Writes OUT/summary.json and OUT/topdown.png;\n"
                 "with --frames K also every K-th camera frame of robot 0 (OUT/frame_NNNNNN.png)\n"
                 "and their ground truth (OUT/frames.json).");
  args.standard()
      .option("scenario", "NAME|PATH",
              "scenario name under Config/Scenarios, or its directory/file")
      .option("seed", "N", "override the scenario's seed")
      .option("duration", "S", "override the scenario's duration in seconds")
      .option("out", "DIR", "output directory", "sim_out")
      .option("frames", "K", "save every K-th camera frame of robot 0", "0")
      .option("log", "FILE",
              "write a cycle log (LCM log file) of every robot with a cognition, for `cuefusion "
              "replay`")
      .option("remote-robot", "ID",
              "run this robot's cognition in another process: `cuefusion robot --robot ID` with "
              "the same --scenario and --lcm, started before or after (it may load for 60 s)")
      .option("lcm", "URL", "LCM provider of --remote-robot",
              "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304")
      .flag("no-camera", "do not render camera images")
      .flag("quiet", "no progress on stderr");
  if (!args.parse(argv)) return 0;
  if (!args.has("scenario")) throw UsageError("sim: --scenario is required");
  const std::filesystem::path root = args.get("config");
  const sim2d::ScenarioLocation location = sim2d::resolveScenario(root, args.get("scenario"));
  sim2d::ScenarioSettings scenario = sim2d::loadScenarioFile(location.file);

  sim2d::SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  if (args.has("seed")) {
    const int seed = args.getInt("seed");
    if (seed < 0) throw UsageError("sim: --seed must be >= 0");
    options.seed = static_cast<std::uint64_t>(seed);
  }
  if (args.has("duration")) {
    const double duration = args.getDouble("duration");
    if (!(duration > 0.0)) throw UsageError("sim: --duration must be > 0");
    options.duration_s = duration;
  }
  if (args.has("no-camera")) options.camera = false;
  const int frames_every = args.getInt("frames");
  if (frames_every < 0) throw UsageError("sim: --frames must be >= 0");
  const std::filesystem::path out = args.get("out");
  std::filesystem::create_directories(out);

  std::optional<lcm::LCM> lcm;
  LcmRemoteCognition* remote = nullptr;
  if (args.has("remote-robot")) {
    const int remote_id = args.getInt("remote-robot");
    lcm.emplace(args.get("lcm"));
    if (!lcm->good()) throw Error("sim: cannot open LCM provider '" + args.get("lcm") + "'");
    // remote_id by value: this block ends before the simulator calls the factory.
    options.remote_cognition =
        [&lcm, &remote, remote_id](int robot_id) -> std::unique_ptr<sim2d::RemoteCognition> {
      if (robot_id != remote_id) return nullptr;
      auto link = std::make_unique<LcmRemoteCognition>(*lcm, robot_id);
      remote = link.get();
      return link;
    };
  }
  const auto begin = std::chrono::steady_clock::now();
  sim2d::Simulator sim(std::move(scenario), options);
  if (args.has("remote-robot") && remote == nullptr)
    throw UsageError("sim: --remote-robot " + args.get("remote-robot") +
                     " is no robot with a cognition in this scenario");
  std::optional<CycleLogObserver> log;
  if (args.has("log")) sim.observeCognitions(&log.emplace(args.get("log")));
  const bool save_frames = frames_every > 0 && sim.cameraEnabled();
  if (frames_every > 0 && !sim.cameraEnabled())
    std::cerr << "sim: cameras are off (--no-camera or camera.enabled: false); "
                 "no frames saved\n";
  const int camera_robot = sim.robotIds().front();
  nlohmann::json frames = nlohmann::json::array();
  const bool progress = !args.has("quiet");
  // On a terminal the progress line overwrites itself; in a log it is one line per report.
  const bool tty = isatty(STDERR_FILENO) != 0;
  const char* line_start = tty ? "\r" : "";
  const char* line_end = tty ? "" : "\n";
  double next_report_s = 0.0;
  while (!sim.finished()) {
    const std::int64_t cycle = sim.cycle();
    const bool save = save_frames && cycle % frames_every == 0;
    if (save) sim.requestFrame(camera_robot);
    sim.runCycle();
    if (save && sim.lastFrame(camera_robot) != nullptr) {
      const std::string name = frameName(cycle);
      cv::imwrite((out / name).string(), sim.lastFrame(camera_robot)->bgr);
      frames.push_back({{"file", name},
                        {"cycle", cycle},
                        {"time_s", static_cast<double>(cycle) * sim2d::Simulator::kCycle_s},
                        {"robot", camera_robot},
                        {"truth", sim2d::groundTruthJson(*sim.lastFrameTruth(camera_robot))}});
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (progress && wall >= next_report_s) {
      std::fprintf(stderr, "%ssim %s: %.1f / %.1f s simulated%s", line_start,
                   sim.scenario().name.c_str(), sim.time_s(), sim.scenario().duration_s, line_end);
      next_report_s = wall + 1.0;
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (progress)
    std::fprintf(stderr, "%ssim %s: %.1f s simulated in %.2f s wall\n", line_start,
                 sim.scenario().name.c_str(), sim.time_s(), wall_s);

  nlohmann::json summary = sim2d::runSummary(sim, sim.scenario().name, wall_s);
  if (remote != nullptr) {
    summary["remote_robot"] = {{"id", args.getInt("remote-robot")},
                               {"missed_cycles", remote->missedCycles()}};
    if (remote->missedCycles() > 0)
      std::cerr << "sim: the remote robot missed " << remote->missedCycles()
                << " cycles (stood still in them)\n";
  }
  writeText(out / "summary.json", summary.dump(2) + "\n");
  cv::imwrite((out / "topdown.png").string(), sim2d::drawTopDown(sim));
  if (save_frames) writeText(out / "frames.json", frames.dump(2) + "\n");

  if (args.has("json")) {
    std::cout << summary.dump(2) << "\n";
  } else {
    std::cout << "scenario " << sim.scenario().name << " seed " << sim.scenario().seed << ": "
              << (summary["passed"].get<bool>() ? "PASSED" : "FAILED") << " (" << sim.time_s()
              << " s simulated, " << summary["realtime_factor"] << "x real time)\n";
    for (const auto& r : summary["robots"])
      std::cout << "  robot " << r["id"] << " (" << r["controller"].get<std::string>()
                << "): collisions " << r["collisions"] << ", min clearance " << r["min_clearance_m"]
                << " m, path " << r["path_length_m"] << " m"
                << (r["reached_target"].is_null()
                        ? ""
                        : (r["reached_target"].get<bool>() ? ", reached target"
                                                           : ", target not reached"))
                << "\n";
    for (const auto& p : summary["predicates"])
      std::cout << "  " << (p["passed"].get<bool>() ? "ok     " : "FAILED ")
                << p["type"].get<std::string>() << " robot " << p["robot"] << ": "
                << p["detail"].get<std::string>() << "\n";
    std::cout << "wrote " << (out / "summary.json").string() << ", "
              << (out / "topdown.png").string()
              << (save_frames ? ", " + std::to_string(frames.size()) + " frames" : "")
              << (log ? ", " + args.get("log") + " (" + std::to_string(log->cycles()) +
                            " robot cycles)"
                      : "")
              << "\n";
  }
  return 0;  // the run completed; whether it passed is in the output and summary.json
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(Sim, "sim", "run a Sim2D scenario headless (summary.json, topdown.png, frames)",
                  cuefusion::app::runSim)
