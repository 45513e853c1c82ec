// cuefusion experiment seeds: one scenario run headless once per seed, with the scenario's own
// predicates judged per seed (what `demo --seed N` reports for one seed) and counted over all.
// The rendered `crossing` figures in the README ("53 of 61 pass") are this command's output.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Apps/Common/OrderedParallel.h"
#include "Sim2D/Output/RunSummary.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::app {
namespace {

/// One seed's outcome (runOutcome: the summary without its wall-clock fields).
nlohmann::json runSeed(const sim2d::ScenarioSettings& scenario, const std::string& config_scenario,
                       const std::filesystem::path& root, std::uint64_t seed,
                       std::optional<double> duration_s) {
  sim2d::SimulatorOptions options;
  options.duration_s = duration_s;
  options.config_root = root;
  options.config_scenario = config_scenario;
  options.seed = seed;
  sim2d::Simulator sim(scenario, options);
  sim.run();
  return sim2d::runOutcome(sim, scenario.name);
}

/// The robots the framework's cognition drives (the others are scripted walkers).
std::vector<nlohmann::json> cognitionRobots(const nlohmann::json& summary) {
  std::vector<nlohmann::json> robots;
  for (const auto& r : summary["robots"])
    if (r["controller"] == "cognition") robots.push_back(r);
  return robots;
}

/// One line per seed: verdict, the cognition robots' collisions and clearance, failed predicates.
std::string seedLine(const nlohmann::json& summary) {
  std::string line = "seed " + std::to_string(summary["seed"].get<std::uint64_t>()) + ": " +
                     (summary["passed"].get<bool>() ? "passed" : "FAILED");
  for (const auto& r : cognitionRobots(summary)) {
    char text[160];
    std::snprintf(text, sizeof text, ", robot %d: %d collision(s), min clearance %.3f m%s",
                  r["id"].get<int>(), r["collisions"].get<int>(),
                  r["min_clearance_m"].get<double>(),
                  r["reached_target"].is_boolean()
                      ? (r["reached_target"].get<bool>() ? ", goal reached" : ", goal NOT reached")
                      : "");
    line += text;
  }
  for (const auto& p : summary["predicates"])
    if (!p["passed"].get<bool>())
      line += " | " + p["type"].get<std::string>() + ": " + p["detail"].get<std::string>();
  return line;
}

int runExperimentSeeds(const std::vector<std::string>& argv) {
  Arguments args("experiment seeds",
                 "Runs one scenario headless once per seed (SEED, SEED+1, ...) with its own\n"
                 "config selection -- for `crossing`, the whole pipeline on rendered images, as\n"
                 "`demo` -- and judges the scenario's predicates on each run. Prints one line\n"
                 "per seed and how many seeds pass every predicate, fail each kind of\n"
                 "predicate, and the mean minimum clearance of the cognition robots.");
  args.standard()
      .option("scenario", "NAME|PATH", "scenario", "crossing")
      .option("seed", "N", "seed of the first run", "1")
      .option("trials", "N", "number of seeds", "61")
      .option("duration", "S", "override the scenario's duration in seconds")
      .option("jobs", "N",
              "runs on N threads at once; the output is the same for every N (each run owns its "
              "simulator)",
              "1")
      .flag("quiet", "no progress on stderr");
  if (!args.parse(argv)) return 0;
  const int first = args.getInt("seed");
  const int trials = args.getInt("trials");
  const int jobs = args.getInt("jobs");
  if (first < 0 || trials < 1) throw UsageError("experiment seeds: --seed >= 0 and --trials >= 1");
  if (jobs < 1) throw UsageError("experiment seeds: --jobs must be >= 1");
  std::optional<double> duration_s;
  if (args.has("duration")) {
    duration_s = args.getDouble("duration");
    if (!(*duration_s > 0.0)) throw UsageError("experiment seeds: --duration must be > 0");
  }
  const std::filesystem::path root = args.get("config");
  const sim2d::ScenarioLocation location = sim2d::resolveScenario(root, args.get("scenario"));
  // Read once: a bad file is one error before any run, and every run starts from the same settings.
  const sim2d::ScenarioSettings scenario = sim2d::loadScenarioFile(location.file);
  const bool json = args.has("json");
  const bool progress = !args.has("quiet");

  int passed = 0;
  std::map<std::string, std::vector<std::uint64_t>> failed_by_predicate;
  double clearance_sum = 0.0;
  int clearance_count = 0;
  nlohmann::json seeds = nlohmann::json::array();
  runInOrder<nlohmann::json>(
      trials, jobs,
      [&](int i) {
        return runSeed(scenario, location.config_scenario, root,
                       static_cast<std::uint64_t>(first) + static_cast<std::uint64_t>(i),
                       duration_s);
      },
      [&](int i, nlohmann::json&& summary) {
        const auto seed = summary["seed"].get<std::uint64_t>();
        if (summary["passed"].get<bool>()) ++passed;
        std::vector<std::string> failed;
        for (const auto& p : summary["predicates"])
          if (!p["passed"].get<bool>()) failed.push_back(p["type"].get<std::string>());
        // A kind of predicate counts once per seed, however many robots failed it.
        std::sort(failed.begin(), failed.end());
        failed.erase(std::unique(failed.begin(), failed.end()), failed.end());
        for (const auto& type : failed) failed_by_predicate[type].push_back(seed);
        for (const auto& r : cognitionRobots(summary)) {
          clearance_sum += r["min_clearance_m"].get<double>();
          ++clearance_count;
        }
        if (!json) std::printf("%s\n", seedLine(summary).c_str());
        if (progress) std::fprintf(stderr, "experiment seeds: %d/%d\n", i + 1, trials);
        seeds.push_back(std::move(summary));
      });
  const double mean_clearance_m = clearance_count > 0 ? clearance_sum / clearance_count : 0.0;
  if (json) {
    nlohmann::json failed = nlohmann::json::object();
    for (const auto& [type, list] : failed_by_predicate) failed[type] = list;
    const nlohmann::json out{{"scenario", scenario.name},
                             {"first_seed", first},
                             {"trials", trials},
                             {"passed", passed},
                             {"failed_seeds", failed},
                             {"mean_min_clearance_m", mean_clearance_m},
                             {"runs", seeds}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("experiment seeds: scenario %s, seeds %d..%d: %d of %d pass every predicate\n",
              scenario.name.c_str(), first, first + trials - 1, passed, trials);
  for (const auto& [type, list] : failed_by_predicate) {
    std::string which;
    for (const auto seed : list) which += (which.empty() ? "" : ", ") + std::to_string(seed);
    std::printf("  %-16s failed in %zu: %s\n", type.c_str(), list.size(), which.c_str());
  }
  std::printf("  mean minimum clearance of the cognition robots: %.3f m\n", mean_clearance_m);
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(ExperimentSeeds, "experiment seeds",
                  "one scenario once per seed, its predicates judged per run and counted",
                  cuefusion::app::runExperimentSeeds)
