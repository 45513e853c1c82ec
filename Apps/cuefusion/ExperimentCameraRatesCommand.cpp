// cuefusion experiment camera-rates: how often the rendered camera schemes (ColorMap, MSERSIFT-
// Detector) report a robot in the camera's view, by distance and by whether a nearer robot
// hides it, over whole navigation runs; and the PerceptOracle knots that imitate those rates.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/CameraDetectionRates.h"
#include "Apps/Common/Command.h"
#include "Apps/Common/OrderedParallel.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Perception/ColorObstaclePercept.h"
#include "Representations/Perception/FeatureObstaclePercept.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::app {
namespace {

/// Distance bins: finer where the rates change fast (near the camera's blind zone).
const std::vector<double> kEdges = {0.3, 0.4,  0.5, 0.6,  0.7, 0.8, 0.9, 1.0, 1.25,
                                    1.5, 1.75, 2.0, 2.25, 2.5, 3.0, 3.5, 4.0};
constexpr const char* kSchemes[] = {"color", "feature"};  ///< PerceptOracle's blocks (VC, VM)

CameraRateTally runOne(const sim2d::ScenarioLocation& location, const sim2d::SimulatorOptions& base,
                       std::uint64_t seed) {
  sim2d::SimulatorOptions options = base;
  options.seed = seed;
  sim2d::Simulator sim(sim2d::loadScenarioFile(location.file), options);
  const int robot = sim.robotIds().front();
  Cognition* cognition = sim.cognition(robot);
  if (cognition == nullptr)
    throw Error("experiment camera-rates: robot " + std::to_string(robot) + " of scenario '" +
                sim.scenario().name + "' runs no cognition");
  CameraRateTally tally(kEdges, {});
  while (!sim.finished()) {
    sim.runCycle();
    const GroundTruth* truth = sim.lastFrameTruth(robot);
    if (truth == nullptr)
      throw Error("experiment camera-rates: scenario '" + sim.scenario().name +
                  "' renders no camera frames (camera: {enabled: true} needed)");
    auto& blackboard = cognition->blackboard();
    tally.add(*truth, blackboard.get<JointAngles>().head_yaw_rad,
              blackboard.get<ColorObstaclePercept>().obstacles,
              blackboard.get<FeatureObstaclePercept>().obstacles);
  }
  return tally;
}

double rate(long part, long whole) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

int runCameraRates(const std::vector<std::string>& argv) {
  Arguments args(
      "experiment camera-rates",
      "Robot 0 runs the whole pipeline on rendered frames through a scenario's runs\n"
      "(default: crossing-dense-rendered, the navigation trials' scene). Every cycle,\n"
      "each robot within the camera's view (PerceptOracle's 47.8 degrees around the head\n"
      "yaw) counts as found by VC or VM when a percept of that scheme lies within 0.15\n"
      "rad of its bearing and 30 % (at least 0.2 m) of its distance. Prints the rates by\n"
      "distance, for robots whose centre a nearer robot hides and for the rest, and the\n"
      "PerceptOracle detection_rate_by_distance knots and hidden_rate_factor that\n"
      "imitate them, and the percepts per cycle that match no robot.");
  args.standard()
      .option("scenario", "NAME|PATH", "scenario", "crossing-dense-rendered")
      .option("seed", "N", "first run's seed (runs use N, N+1, ...)", "101")
      .option("runs", "K", "number of runs", "20")
      .option("duration", "S", "override the scenario's duration in seconds")
      .option("min-robots", "M", "robot-frames a bin needs to become a knot", "100")
      .option("jobs", "J", "runs in parallel (results are the same for any J)", "1");
  if (!args.parse(argv)) return 0;
  const std::filesystem::path root = args.get("config");
  const auto location = sim2d::resolveScenario(root, args.get("scenario"));
  sim2d::SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  if (args.has("duration")) options.duration_s = args.getDouble("duration");
  const int seed = args.getInt("seed");
  const int runs = args.getInt("runs");
  const int jobs = args.getInt("jobs");
  const int min_robots = args.getInt("min-robots");
  if (seed < 0) throw UsageError("experiment camera-rates: --seed must be >= 0");
  if (runs < 1) throw UsageError("experiment camera-rates: --runs must be >= 1");
  if (jobs < 1) throw UsageError("experiment camera-rates: --jobs must be >= 1");
  if (min_robots < 1) throw UsageError("experiment camera-rates: --min-robots must be >= 1");

  CameraRateTally total(kEdges, {});
  runInOrder<CameraRateTally>(
      runs, jobs,
      [&](int i) {
        return runOne(location, options,
                      static_cast<std::uint64_t>(seed) + static_cast<std::uint64_t>(i));
      },
      [&](int i, CameraRateTally&& tally) {
        total.merge(tally);
        if (!args.has("json"))
          std::fprintf(stderr, "\rexperiment camera-rates: run %d of %d", i + 1, runs);
      });
  if (!args.has("json")) std::fprintf(stderr, "\n");

  // Knots: each bin with enough visible robot-frames, at its centre. The hidden factor: the
  // hidden robots found, over those the visible rate of their bin would find.
  nlohmann::json bins = nlohmann::json::array();
  nlohmann::json knots = nlohmann::json::object();
  nlohmann::json hidden_factor = nlohmann::json::object();
  for (std::size_t s = 0; s < 2; ++s) {
    nlohmann::json scheme_knots = nlohmann::json::array();
    double hidden_found = 0.0;
    double hidden_expected = 0.0;
    for (std::size_t b = 0; b < total.bins(); ++b) {
      const CameraRateCell& visible = total.cell(b, false);
      const CameraRateCell& hidden = total.cell(b, true);
      if (visible.robots < min_robots) continue;
      const double r = rate(visible.detected[s], visible.robots);
      const double centre = 0.5 * (total.binEdges()[b] + total.binEdges()[b + 1]);
      scheme_knots.push_back(
          {std::round(centre * 1000.0) / 1000.0, std::round(r * 1000.0) / 1000.0});
      hidden_found += static_cast<double>(hidden.detected[s]);
      hidden_expected += r * static_cast<double>(hidden.robots);
    }
    knots[kSchemes[s]] = scheme_knots;
    hidden_factor[kSchemes[s]] =
        hidden_expected > 0.0
            ? std::round(1000.0 * std::min(1.0, hidden_found / hidden_expected)) / 1000.0
            : 1.0;
  }
  nlohmann::json phantoms = nlohmann::json::object();
  for (std::size_t s = 0; s < 2; ++s)
    phantoms[kSchemes[s]] = rate(total.unmatchedPercepts(s), total.cycles());
  for (std::size_t b = 0; b < total.bins(); ++b) {
    nlohmann::json row{{"from_m", total.binEdges()[b]}, {"to_m", total.binEdges()[b + 1]}};
    for (const bool is_hidden : {false, true}) {
      const CameraRateCell& c = total.cell(b, is_hidden);
      nlohmann::json cell{{"robot_frames", c.robots}};
      for (std::size_t s = 0; s < 2; ++s) {
        const std::string name = s == 0 ? "vc" : "vm";
        cell[name + "_rate"] = rate(c.detected[s], c.robots);
        cell[name + "_mean_relative_error"] =
            c.detected[s] > 0
                ? nlohmann::json(c.relative_error_sum[s] / static_cast<double>(c.detected[s]))
                : nlohmann::json(nullptr);
      }
      row[is_hidden ? "hidden" : "visible"] = cell;
    }
    bins.push_back(row);
  }
  if (args.has("json")) {
    std::cout << nlohmann::json{{"experiment", "camera-rates"},
                                {"scenario", args.get("scenario")},
                                {"seed", seed},
                                {"runs", runs},
                                {"bins", bins},
                                {"detection_rate_by_distance", knots},
                                {"hidden_rate_factor", hidden_factor},
                                {"cycles", total.cycles()},
                                {"unmatched_per_cycle", phantoms}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf("experiment camera-rates (%s, seeds %d-%d): robots in the camera's view, found by\n",
              args.get("scenario").c_str(), seed, seed + runs - 1);
  std::printf(
      "  distance (m)   visible: frames   VC %%   VM %%  (|rel. err| VC, VM)"
      "   hidden: frames   VC %%   VM %%\n");
  for (std::size_t b = 0; b < total.bins(); ++b) {
    const CameraRateCell& v = total.cell(b, false);
    const CameraRateCell& h = total.cell(b, true);
    if (v.robots == 0 && h.robots == 0) continue;
    auto err = [&](std::size_t s) {
      char text[16];
      if (v.detected[s] == 0) return std::string("   -  ");
      std::snprintf(text, sizeof text, "%4.1f %%",
                    100.0 * v.relative_error_sum[s] / static_cast<double>(v.detected[s]));
      return std::string(text);
    };
    std::printf("  %4.2f-%4.2f     %14ld  %5.1f  %5.1f  (%s, %s)  %15ld  %5.1f  %5.1f\n",
                total.binEdges()[b], total.binEdges()[b + 1], v.robots,
                100.0 * rate(v.detected[0], v.robots), 100.0 * rate(v.detected[1], v.robots),
                err(0).c_str(), err(1).c_str(), h.robots, 100.0 * rate(h.detected[0], h.robots),
                100.0 * rate(h.detected[1], h.robots));
  }
  std::printf("percepts matching no robot, per cycle (%ld cycles): VC %.3f, VM %.3f\n",
              total.cycles(), phantoms["color"].get<double>(), phantoms["feature"].get<double>());
  std::printf("PerceptOracle (bins with at least %d visible robot-frames):\n", min_robots);
  for (const char* scheme : kSchemes) {
    std::printf("  %s:\n    detection_rate_by_distance: %s\n    hidden_rate_factor: %s\n", scheme,
                knots[scheme].dump().c_str(), hidden_factor[scheme].dump().c_str());
  }
  return 0;
}

}  // namespace

CUEFUSION_COMMAND(ExperimentCameraRates, "experiment camera-rates",
                  "how often the rendered camera schemes find a robot in view, by distance "
                  "(PerceptOracle's knots)",
                  runCameraRates)

}  // namespace cuefusion::app
