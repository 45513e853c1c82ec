// cuefusion demo: the whole pipeline on the `crossing` scenario — rendered images, ColorMap,
// MSER-SIFT, sonar, fusion, potential-field walking — with pictures and a one-screen summary.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/CognitionTrace.h"
#include "Apps/Common/Command.h"
#include "Apps/Common/CycleLogObserver.h"
#include "Framework/Math/Pose2DMath.h"
#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Perception/ColorObstaclePercept.h"
#include "Representations/Perception/FeatureObstaclePercept.h"
#include "Sim2D/Output/RunSummary.h"
#include "Sim2D/Output/TopDownView.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::app {
namespace {

constexpr double kPixelsPerM = 80.0;

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw Error("cannot write " + file.string());
}

std::string frameName(std::int64_t cycle) {
  std::ostringstream name;
  name << "frame_" << std::setw(6) << std::setfill('0') << cycle << ".png";
  return name.str();
}

void drawBox(cv::Mat& image, const ImageObstacle& o, const cv::Scalar& color, int thickness,
             const std::string& label) {
  const cv::Rect box(o.x_px, o.y_px, o.width_px, o.height_px);
  cv::rectangle(image, box, color, thickness);
  cv::putText(image, label, box.tl() + cv::Point(2, -4), cv::FONT_HERSHEY_SIMPLEX, 0.45, color, 1,
              cv::LINE_AA);
}

/// The camera frame with ground truth (thin green), VC (cyan) and VM (pink, as the paper's
/// Figure 6) detections.
cv::Mat annotateFrame(const sim2d::RenderedFrame& frame, const GroundTruth& truth,
                      Blackboard& blackboard) {
  cv::Mat image = frame.bgr.clone();
  for (const auto& o : truth.obstacles) {
    if (!o.in_view) continue;
    cv::rectangle(image, cv::Rect(o.box_x_px, o.box_y_px, o.box_width_px, o.box_height_px),
                  cv::Scalar(0, 200, 0), 1);
  }
  auto metres = [](double d) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << d << " m";
    return s.str();
  };
  for (const auto& o : blackboard.get<ColorObstaclePercept>().obstacles)
    drawBox(image, o, cv::Scalar(255, 255, 0), 1, "VC " + metres(o.distance_m));
  for (const auto& o : blackboard.get<FeatureObstaclePercept>().obstacles)
    drawBox(image, o, cv::Scalar(255, 0, 255), 2, "VM " + metres(o.distance_m));
  return image;
}

int runDemo(const std::vector<std::string>& argv) {
  Arguments args("demo",
                 "Run the whole pipeline on a scenario (default: crossing) and write OUT/:\n"
                 "summary.json, topdown.png (trajectories and the tracked obstacles' estimates),\n"
                 "camera frames with detections drawn, timing.json and summary.txt.");
  args.standard()
      .option("scenario", "NAME|PATH", "scenario", "crossing")
      .option("seed", "N", "override the scenario's seed", "1")
      .option("duration", "S", "override the scenario's duration in seconds")
      .option("out", "DIR", "output directory", "demo")
      .option("frames", "K", "save every K-th camera frame of robot 0", "30")
      .option("log", "FILE", "also write a cycle log (LCM log file) for `cuefusion replay`")
      .flag("trace",
            "robot 0's pose, walk request, tracks, percepts and nearby truth every 0.1 s "
            "(stderr)");
  if (!args.parse(argv)) return 0;
  const std::filesystem::path root = args.get("config");
  const auto location = sim2d::resolveScenario(root, args.get("scenario"));
  sim2d::SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  const int seed = args.getInt("seed");
  if (seed < 0) throw UsageError("demo: --seed must be >= 0");
  options.seed = static_cast<std::uint64_t>(seed);
  if (args.has("duration")) options.duration_s = args.getDouble("duration");
  const int frames_every = args.getInt("frames");
  if (frames_every <= 0) throw UsageError("demo: --frames must be > 0");
  const std::filesystem::path out = args.get("out");
  std::filesystem::create_directories(out);
  const bool trace = args.has("trace");

  const auto begin = std::chrono::steady_clock::now();
  sim2d::Simulator sim(sim2d::loadScenarioFile(location.file), options);
  std::optional<CycleLogObserver> log;
  if (args.has("log")) sim.observeCognitions(&log.emplace(args.get("log")));
  const int robot = sim.robotIds().front();
  Cognition* cognition = sim.cognition(robot);
  if (cognition == nullptr)
    throw Error("demo: robot " + std::to_string(robot) + " of scenario '" + sim.scenario().name +
                "' runs no cognition");
  std::vector<Eigen::Vector2d> estimates_field;  // tracked obstacles, in field coordinates
  int saved = 0;
  double next_report_s = 0.0;
  while (!sim.finished()) {
    const std::int64_t cycle = sim.cycle();
    const bool save = cycle % frames_every == 0;
    if (save) sim.requestFrame(robot);
    sim.runCycle();
    auto& blackboard = cognition->blackboard();
    if (trace) printCognitionTrace(stderr, "demo", static_cast<std::uint64_t>(seed), sim, robot);
    if (cycle % 5 == 0) {
      const Pose2D pose = sim.robotPose(robot);
      for (const auto& t : blackboard.get<TrackedObstacles>().obstacles)
        estimates_field.push_back(transformPoint(pose, t.position_m));
    }
    if (save && sim.lastFrame(robot) != nullptr) {
      cv::imwrite((out / frameName(cycle)).string(),
                  annotateFrame(*sim.lastFrame(robot), *sim.lastFrameTruth(robot), blackboard));
      ++saved;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (wall >= next_report_s) {
      std::fprintf(stderr, "\rdemo %s: %.1f / %.1f s simulated", sim.scenario().name.c_str(),
                   sim.time_s(), sim.scenario().duration_s);
      next_report_s = wall + 1.0;
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::fprintf(stderr, "\n");

  const nlohmann::json summary = sim2d::runSummary(sim, sim.scenario().name, wall_s);
  writeText(out / "summary.json", summary.dump(2) + "\n");
  cv::Mat topdown = sim2d::drawTopDown(sim, kPixelsPerM);
  for (const auto& p : estimates_field)
    cv::circle(topdown, sim2d::topDownPixel(sim, p, kPixelsPerM), 2, cv::Scalar(0, 165, 255),
               cv::FILLED);
  cv::imwrite((out / "topdown.png").string(), topdown);

  nlohmann::json timing = nlohmann::json::array();
  std::ostringstream text;
  text << std::fixed << std::setprecision(2);
  text << "cuefusion demo: scenario " << sim.scenario().name << ", seed " << seed << "\n"
       << "simulated " << sim.time_s() << " s in " << wall_s << " s ("
       << sim.time_s() / std::max(wall_s, 1e-9) << "x real time)\n";
  for (const auto& r : summary["robots"]) {
    if (r["id"] != robot) continue;
    text << "robot " << robot << ": collisions " << r["collisions"].get<int>()
         << ", minimum clearance " << r["min_clearance_m"].get<double>() << " m, path "
         << r["path_length_m"].get<double>() << " m, goal "
         << (r["reached_target"].is_boolean() && r["reached_target"].get<bool>() ? "reached"
                                                                                 : "NOT reached")
         << "\n";
  }
  text << "verdict: " << (summary["passed"].get<bool>() ? "PASSED" : "FAILED")
       << " (all scenario predicates)\n"
       << "per-module time (ms per cycle, mean / max):\n";
  for (const auto& t : cognition->timing()) {
    text << "  " << std::left << std::setw(26) << t.module << std::right << std::setw(8)
         << t.meanMs() << " / " << std::setw(8) << t.max_ms << "\n";
    timing.push_back({{"module", t.module}, {"mean_ms", t.meanMs()}, {"max_ms", t.max_ms}});
  }
  text << "wrote " << out.string() << "/: summary.json, topdown.png, " << saved
       << " annotated frames, timing.json, summary.txt\n";
  if (log)
    text << "wrote the cycle log " << args.get("log") << " (" << log->cycles()
         << " robot cycles; `cuefusion replay " << args.get("log") << "`)\n";
  writeText(out / "timing.json", timing.dump(2) + "\n");
  writeText(out / "summary.txt", text.str());
  if (args.has("json")) {
    nlohmann::json j = summary;
    j["timing"] = timing;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << text.str();
  }
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(Demo, "demo", "the whole pipeline on the crossing scenario, with pictures",
                  cuefusion::app::runDemo)
