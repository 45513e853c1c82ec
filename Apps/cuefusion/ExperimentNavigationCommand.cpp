// cuefusion experiment navigation: safety trials of the crossing scenario per obstacle
// perception policy (none, sonar, colour, MSER-SIFT, fused). A policy is a provider selection
// (Config/Scenarios/navigation-<policy>/modules.yaml), not a code path.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <span>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/CognitionTrace.h"
#include "Apps/Common/CollisionContext.h"
#include "Apps/Common/Command.h"
#include "Apps/Common/OrderedParallel.h"
#include "Apps/Common/RateInterval.h"
#include "Apps/Common/TrackingQuality.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::app {
namespace {

constexpr const char* kPolicies[] = {"none", "sonar", "color", "mser_sift", "fused"};
/// Not the paper's policies: the fused walker and head on perfect obstacle knowledge (oracle),
/// and on perfect knowledge of what the camera saw in the last 3 s (oracle_memory): upper
/// bounds for the walker and for the tracker.
constexpr const char* kUpperBounds[] = {"oracle", "oracle_memory"};

/// The outcome of one crossing trial for robot 0.
struct Trial {
  bool collided = false;
  bool reached = false;
  double time_s = 0.0;  ///< to the goal (reached only)
  double min_clearance_m = 0.0;
  double first_collision_s = -1.0;  ///< time of the first contact (collided only)
  std::string first_partner;        ///< what it touched first ("robot 3", "net")
  /// Robot 0's mean speed towards the partner over the kClosingWindow cycles before the first
  /// contact (field truth; a static partner counts as approached at robot 0's speed). Below
  /// -kClosingMps it was moving away and was walked into by a walker that does not avoid.
  double first_closing_mps = 0.0;
  Eigen::Vector2d end_m = Eigen::Vector2d::Zero();  ///< where robot 0 was at the goal or the end
  std::optional<PartnerContext> partner;            ///< the robot touched first, as robot 0 knew it
  /// With --stand-at-goal: robot 0 stood at its goal from arrival to the scenario's end.
  double standing_s = 0.0;
  bool collided_standing = false;  ///< touched anything but the ball while standing there
  TrackingQuality tracking;        ///< this run's tracking figures, merged in seed order
};

/// Robot 0 moving away from what it touched faster than this was walked into.
constexpr double kClosingMps = 0.02;
/// Cycles before a contact over which robot 0's approach speed is averaged (0.5 s: the
/// contact's own push is not the approach).
constexpr std::size_t kClosingWindow = 15;

/// Where a robot touched robot 0, from robot 0's heading: ahead within 60°, behind beyond 120°.
const char* sideOf(const PartnerContext& partner) {
  const double degrees = std::abs(partner.bearing_rad) * 180.0 / std::numbers::pi;
  return degrees <= 60.0 ? "ahead" : degrees <= 120.0 ? "beside" : "behind";
}

/// The per-trial line's account of the robot touched first.
std::string describePartner(const PartnerContext& partner) {
  char tracked[48];
  if (!partner.untracked_s)
    std::snprintf(tracked, sizeof tracked, "never tracked");
  else if (*partner.untracked_s <= 0.0)
    std::snprintf(tracked, sizeof tracked, "tracked at contact");
  else
    std::snprintf(tracked, sizeof tracked, "last tracked %.1f s before", *partner.untracked_s);
  char text[160];
  std::snprintf(text, sizeof text,
                ", %s at %+.0f deg, %s, inside the camera's near edge for %.1f s", sideOf(partner),
                partner.bearing_rad * 180.0 / std::numbers::pi, tracked, partner.too_near_s);
  return text;
}

/// The same seeds under a baseline config, seed by seed (McNemar): the trials in which only one
/// of the two collides, or reaches the goal, carry the whole difference between them.
nlohmann::json pairedAgainstBaseline(const std::vector<double>& collided,
                                     const std::vector<double>& reached,
                                     const std::vector<Trial>& baseline) {
  int only_baseline = 0;
  int only_this = 0;
  int goal_only_baseline = 0;
  int goal_only_this = 0;
  int baseline_collisions = 0;
  for (std::size_t i = 0; i < baseline.size(); ++i) {
    const bool collides = collided[i] > 0.5;
    const bool arrives = reached[i] > 0.5;
    baseline_collisions += baseline[i].collided ? 1 : 0;
    only_baseline += baseline[i].collided && !collides ? 1 : 0;
    only_this += collides && !baseline[i].collided ? 1 : 0;
    goal_only_baseline += baseline[i].reached && !arrives ? 1 : 0;
    goal_only_this += arrives && !baseline[i].reached ? 1 : 0;
  }
  const int discordant = only_baseline + only_this;
  // Positive: fewer collisions than the baseline.
  const double z = discordant > 0 ? (only_baseline - only_this) / std::sqrt(discordant) : 0.0;
  return {{"baseline_collisions", baseline_collisions},
          {"only_baseline_collides", only_baseline},
          {"only_this_collides", only_this},
          {"z", z},
          {"only_baseline_reaches_goal", goal_only_baseline},
          {"only_this_reaches_goal", goal_only_this}};
}

/// Mean and (population) standard deviation.
nlohmann::json stat(const std::vector<double>& values) {
  if (values.empty()) return {{"mean", nullptr}, {"std", nullptr}, {"n", 0}};
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / static_cast<double>(values.size());
  double var = 0.0;
  for (double v : values) var += (v - mean) * (v - mean);
  return {{"mean", mean},
          {"std", std::sqrt(var / static_cast<double>(values.size()))},
          {"n", values.size()}};
}

/// Runs robot 0 through the scenario until it is inside its target zone or time is up (with
/// stand_at_goal on to the end, counting contacts after the goal apart).
Trial runTrial(const sim2d::ScenarioSettings& scenario, const std::filesystem::path& root,
               const std::string& policy, std::uint64_t seed, bool trace,
               bool stand_at_goal = false) {
  sim2d::SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = "navigation-" + policy;
  options.seed = seed;
  sim2d::Simulator sim(scenario, options);
  const sim2d::RobotSettings& robot = scenario.robots.front();
  const Eigen::Vector2d goal(robot.target.x_m, robot.target.y_m);
  Trial trial;
  std::deque<Eigen::Vector2d> recent{sim.robotPose(robot.id).translation_m};  // oldest first
  bool contact_seen = false;
  CollisionContext context;
  double clearance_at_goal_m = 0.0;
  while (!sim.finished()) {
    sim.runCycle();
    if (trial.reached) continue;  // standing at the goal until the end (--stand-at-goal)
    const Eigen::Vector2d position = sim.robotPose(robot.id).translation_m;
    if (Cognition* cognition = sim.cognition(robot.id); cognition != nullptr) {
      Blackboard& bb = cognition->blackboard();
      context.add(sim.time_s(), bb.get<TrackedObstacles>(), bb.get<GroundTruth>());
      // The cognition's own frame time: a track seen this cycle has last_seen_s equal to it.
      trial.tracking.add(bb.get<FrameInfo>().time_s, bb.get<TrackedObstacles>(),
                         bb.get<GroundTruth>());
    }
    if (const sim2d::ContactEvent* first = sim.records().front().firstCollision();
        first != nullptr && !contact_seen) {
      contact_seen = true;
      const Eigen::Vector2d velocity =
          (recent.back() - recent.front()) /
          (sim2d::Simulator::kCycle_s *
           static_cast<double>(std::max<std::size_t>(recent.size() - 1, 1)));
      Eigen::Vector2d towards = velocity.normalized();
      if (first->partner.kind == sim2d::EntityKind::robot) {
        towards = (sim.robotPose(first->partner.id).translation_m - position).normalized();
        trial.partner = context.partner(first->partner.id);
      }
      trial.first_closing_mps = velocity.norm() > 0.0 ? velocity.dot(towards) : 0.0;
    }
    recent.push_back(position);
    if (recent.size() > kClosingWindow + 1) recent.pop_front();
    if (trace) printCognitionTrace(stderr, policy, seed, sim, robot.id);
    if ((sim.robotPose(robot.id).translation_m - goal).norm() <= robot.target.radius_m) {
      trial.reached = true;
      trial.time_s = sim.time_s();
      trial.end_m = position;
      clearance_at_goal_m = sim.records().front().min_clearance_m;
      // It stands from here on: later bumps are not navigation (--stand-at-goal counts them
      // apart).
      if (!stand_at_goal) break;
    }
  }
  const sim2d::RobotRecord& record = sim.records().front();
  // Navigation: the contacts until the goal (all of them when it was not reached).
  const auto navigating = [&](const sim2d::ContactEvent& c) {
    return !trial.reached || c.time_s <= trial.time_s;
  };
  const auto first = std::find_if(record.contacts.begin(), record.contacts.end(),
                                  [&](const sim2d::ContactEvent& c) {
                                    return sim2d::RobotRecord::isCollision(c) && navigating(c);
                                  });
  trial.collided = first != record.contacts.end();
  trial.min_clearance_m = trial.reached ? clearance_at_goal_m : record.min_clearance_m;
  if (trial.collided) {
    trial.first_collision_s = first->time_s;
    trial.first_partner = sim2d::entityKindName(first->partner.kind);
    if (first->partner.kind == sim2d::EntityKind::robot)
      trial.first_partner += " " + std::to_string(first->partner.id);
  }
  if (!trial.reached) trial.end_m = sim.robotPose(robot.id).translation_m;
  if (trial.reached && stand_at_goal) {
    trial.standing_s = sim.time_s() - trial.time_s;
    trial.collided_standing = std::any_of(
        record.contacts.begin(), record.contacts.end(),
        [&](const auto& c) { return sim2d::RobotRecord::isCollision(c) && !navigating(c); });
  }
  return trial;
}

int runExperimentNavigation(const std::vector<std::string>& argv) {
  Arguments args("experiment navigation",
                 "Safety trials (paper §4.3): robot 0 crosses the field among eight random\n"
                 "walkers crossing its path (scenario crossing-dense) with each obstacle "
                 "perception policy --\n"
                 "none (no avoidance), sonar only, colour only, MSER-SIFT only, fused -- and\n"
                 "reports collision rate, goal rate, mean time to the goal and minimum\n"
                 "clearance. Trial i uses seed SEED+i. Vision percepts come from PerceptOracle\n"
                 "(see docs/results-navigation.md).");
  args.standard()
      .option("trials", "N", "trials per policy", "20")
      .option("seed", "N", "seed of the first trial", "1")
      .option("scenario", "NAME", "scenario file to run", "crossing-dense")
      .option("policies", "LIST",
              "comma-separated subset of none,sonar,color,mser_sift,fused (and the upper bounds "
              "oracle: perfect obstacle knowledge, oracle_memory: perfect knowledge of what the "
              "camera saw in the last 3 s)",
              "none,sonar,color,mser_sift,fused")
      .option("baseline-config", "DIR",
              "also run every trial with this config root and compare seed by seed (JSON "
              "\"paired\"; the scenario file still comes from --config)")
      .flag(
          "stand-at-goal",
          "after reaching the goal robot 0 stands there until the scenario ends (the demo does);\n"
          "contacts then are counted apart (JSON \"standing\"), the navigation figures are\n"
          "unchanged")
      .option("jobs", "N",
              "trials run on N threads at once; the output is the same for every N (--trace "
              "needs 1)",
              "1")
      .flag("quiet", "no progress on stderr")
      .flag("per-trial", "one line per trial on stderr (seed, outcome, end position)")
      .flag("trace",
            "robot 0's pose, walk request, tracks, percepts and nearby truth every 0.1 s (stderr)");
  if (!args.parse(argv)) return 0;
  const int trials = args.getInt("trials");
  const int first_seed = args.getInt("seed");
  if (trials < 1) throw UsageError("experiment navigation: --trials must be >= 1");
  if (first_seed < 0) throw UsageError("experiment navigation: --seed must be >= 0");
  const int jobs = args.getInt("jobs");
  if (jobs < 1) throw UsageError("experiment navigation: --jobs must be >= 1");
  // Every cycle's trace line goes straight to stderr: trials at once would interleave them.
  if (jobs > 1 && args.has("trace"))
    throw UsageError("experiment navigation: --trace prints one trial at a time, use --jobs 1");
  std::vector<std::string> policies;
  {
    for (const std::string& p : args.getList("policies")) {
      if (p.empty()) continue;
      const auto known = [&p](const auto& names) {
        return std::find(std::begin(names), std::end(names), p) != std::end(names);
      };
      if (!known(kPolicies) && !known(kUpperBounds)) {
        // The names come from the lists, so that a new policy cannot be left out here.
        std::string names;
        for (const auto& list :
             {std::span<const char* const>(kPolicies), std::span<const char* const>(kUpperBounds)})
          for (const char* name : list) names += (names.empty() ? "" : ", ") + std::string(name);
        throw UsageError("experiment navigation: unknown policy '" + p + "' (" + names + ")");
      }
      policies.push_back(p);
    }
  }
  const std::filesystem::path root = args.get("config");
  const auto location = sim2d::resolveScenario(root, args.get("scenario"));
  const sim2d::ScenarioSettings scenario = sim2d::loadScenarioFile(location.file);
  if (scenario.robots.empty() || !scenario.robots.front().has_target)
    throw UsageError("experiment navigation: scenario '" + scenario.name +
                     "' has no robot 0 with a target");

  nlohmann::json result;
  result["scenario"] = scenario.name;
  result["trials"] = trials;
  result["first_seed"] = first_seed;
  const bool progress = !args.has("quiet");
  for (const auto& policy : policies) {
    std::vector<double> collided, walked_into, reached, times, clearances;
    std::vector<double> collided_standing, standing_times;  // reached trials (--stand-at-goal)
    TrackingQuality tracking;
    // First contacts with a robot: where it was, and whether robot 0 had it (docs/navigation.md).
    nlohmann::json partners = {
        {"ahead", 0}, {"beside", 0}, {"behind", 0}, {"untracked_1s", 0}, {"too_near_1s", 0}};
    const auto seed_of = [&](int i) {
      return static_cast<std::uint64_t>(first_seed) + static_cast<std::uint64_t>(i);
    };
    const std::function<Trial(int)> run = [&](int i) {
      return runTrial(scenario, root, policy, seed_of(i), args.has("trace"),
                      args.has("stand-at-goal"));
    };
    const std::function<void(int, Trial&&)> consume = [&](int i, Trial&& t) {
      const auto seed = seed_of(i);
      tracking.merge(t.tracking);
      if (t.reached && args.has("stand-at-goal")) {
        collided_standing.push_back(t.collided_standing ? 1.0 : 0.0);
        standing_times.push_back(t.standing_s);
      }
      collided.push_back(t.collided ? 1.0 : 0.0);
      walked_into.push_back(t.collided && t.first_closing_mps < -kClosingMps ? 1.0 : 0.0);
      reached.push_back(t.reached ? 1.0 : 0.0);
      if (t.reached) times.push_back(t.time_s);
      clearances.push_back(t.min_clearance_m);
      if (t.partner) {
        auto count = [&](const char* key) { partners[key] = partners[key].get<int>() + 1; };
        count(sideOf(*t.partner));
        if (!t.partner->untracked_s || *t.partner->untracked_s > 1.0) count("untracked_1s");
        if (t.partner->too_near_s >= 1.0) count("too_near_1s");
      }
      if (args.has("per-trial"))
        std::fprintf(
            stderr,
            "navigation %-9s seed %3llu: %s%s, clearance %.2f m, end (%.2f, %.2f)"
            "%s%s\n",
            policy.c_str(), static_cast<unsigned long long>(seed), t.reached ? "goal" : "no goal",
            t.collided ? ", COLLISION" : "", t.min_clearance_m, t.end_m.x(), t.end_m.y(),
            t.collided
                ? (" at " + std::to_string(t.first_collision_s) + " s with " + t.first_partner +
                   ", robot 0 approaching it at " + std::to_string(t.first_closing_mps) + " m/s" +
                   (t.partner ? describePartner(*t.partner) : std::string()))
                      .c_str()
                : "",
            t.collided_standing ? ", touched while standing there" : "");
      else if (progress)
        std::fprintf(stderr, "\rnavigation %-9s trial %d/%d", policy.c_str(), i + 1, trials);
    };
    runInOrder(trials, jobs, run, consume);
    if (progress && !args.has("per-trial")) std::fprintf(stderr, "\n");
    std::optional<nlohmann::json> paired;
    if (args.has("baseline-config")) {
      const std::filesystem::path baseline_root = args.get("baseline-config");
      std::vector<Trial> baseline;
      baseline.reserve(static_cast<std::size_t>(trials));
      runInOrder<Trial>(
          trials, jobs,
          [&](int i) { return runTrial(scenario, baseline_root, policy, seed_of(i), false); },
          [&](int, Trial&& t) { baseline.push_back(std::move(t)); });
      paired = pairedAgainstBaseline(collided, reached, baseline);
    }
    nlohmann::json collision_rate = stat(collided);
    const auto collisions = static_cast<long>(std::count(collided.begin(), collided.end(), 1.0));
    const RateInterval interval = wilsonInterval(collisions, trials);
    collision_rate["ci95"] = {interval.low, interval.high};
    result["policies"][policy] = {
        {"collision_rate", collision_rate},    {"walked_into_rate", stat(walked_into)},
        {"goal_rate", stat(reached)},          {"mean_time_s", stat(times)},
        {"min_clearance_m", stat(clearances)}, {"tracking", tracking.summary()},
        {"robot_collisions", partners}};
    if (paired) result["policies"][policy]["paired"] = *paired;
    if (args.has("stand-at-goal"))
      result["policies"][policy]["standing"] = {{"trials", collided_standing.size()},
                                                {"collision_rate", stat(collided_standing)},
                                                {"time_s", stat(standing_times)}};
  }
  if (args.has("json")) {
    std::cout << result.dump(2) << "\n";
    return 0;
  }
  std::printf("navigation: %d trial(s) per policy, scenario %s, seeds %d..%d\n", trials,
              scenario.name.c_str(), first_seed, first_seed + trials - 1);
  std::printf("%-13s %16s %16s %18s %20s\n", "policy", "collision rate", "goal rate",
              "time to goal (s)", "min clearance (m)");
  auto cell = [](const nlohmann::json& s, int width) {
    char text[64];
    if (s["mean"].is_null())
      std::snprintf(text, sizeof text, "%*s", width, "-");
    else
      std::snprintf(text, sizeof text, "%*s", width,
                    (std::to_string(s["mean"].get<double>()).substr(0, 5) + " ± " +
                     std::to_string(s["std"].get<double>()).substr(0, 5))
                        .c_str());
    return std::string(text);
  };
  for (const auto& policy : policies) {
    const auto& p = result["policies"][policy];
    std::printf("%-13s %s %s %s %s\n", policy.c_str(), cell(p["collision_rate"], 16).c_str(),
                cell(p["goal_rate"], 16).c_str(), cell(p["mean_time_s"], 18).c_str(),
                cell(p["min_clearance_m"], 20).c_str());
  }
  std::printf("collisions, with the rate's 95 %% interval (Wilson):");
  for (const auto& policy : policies) {
    const auto& rate = result["policies"][policy]["collision_rate"];
    std::printf(" %s %ld/%d [%.1f, %.1f] %%", policy.c_str(),
                std::lround(rate["mean"].get<double>() * trials), trials,
                100.0 * rate["ci95"][0].get<double>(), 100.0 * rate["ci95"][1].get<double>());
  }
  std::printf("\n");
  std::printf(
      "of which walked into (robot 0 moving away from it at > %.2f m/s over the %.1f s "
      "before):",
      kClosingMps, static_cast<double>(kClosingWindow) * sim2d::Simulator::kCycle_s);
  for (const auto& policy : policies)
    std::printf(" %s %.3f", policy.c_str(),
                result["policies"][policy]["walked_into_rate"]["mean"].get<double>());
  std::printf("\n");
  if (args.has("baseline-config")) {
    std::printf("paired against %s (trials only the baseline / only this collides in):",
                args.get("baseline-config").c_str());
    for (const auto& policy : policies) {
      const auto& p = result["policies"][policy]["paired"];
      std::printf(" %s %d/%d z %.2f", policy.c_str(), p["only_baseline_collides"].get<int>(),
                  p["only_this_collides"].get<int>(), p["z"].get<double>());
    }
    std::printf("\n");
  }
  if (args.has("stand-at-goal")) {
    std::printf("standing at the goal until the end (trials that reached it: touched / all):");
    for (const auto& policy : policies) {
      const auto& standing = result["policies"][policy]["standing"];
      const auto n = standing["trials"].get<long>();
      const double rate =
          n > 0 ? standing["collision_rate"]["mean"].get<double>() * static_cast<double>(n) : 0.0;
      std::printf(" %s %ld/%ld", policy.c_str(), std::lround(rate), n);
    }
    std::printf("\n");
  }
  std::printf("tracking of the true robots within 1.2 m (policies with TrackedObstacles):\n");
  for (const auto& policy : policies) {
    const auto& t = result["policies"][policy]["tracking"];
    if (t["position_error_m"].is_null()) continue;
    std::printf(
        "%-13s missed %.1f %%, position error %.3f m, velocity error %.3f m/s, NEES %.1f (2 "
        "if consistent), phantoms %.3f per cycle\n",
        policy.c_str(), 100.0 * t["missed_fraction"].get<double>(),
        t["position_error_m"].get<double>(), t["velocity_error_mps"].get<double>(),
        t["position_nees"].get<double>(), t["phantoms_per_cycle"].get<double>());
    if (!t["velocity_error_left_view_mps"].is_null())
      std::printf(
          "%-13s velocity error at the last sighting of %ld tracks that left the view: "
          "%.3f m/s\n",
          "", t["left_view"].get<long>(), t["velocity_error_left_view_mps"].get<double>());
  }
  std::printf(
      "paper (§4.3, qualitative): with all cues fused the robot reaches its goal without "
      "touching the moving robots; target here: fused 0 collisions, none collides in most "
      "trials.\n");
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(ExperimentNavigation, "experiment navigation",
                  "safety trials of the crossing scenario per obstacle perception policy",
                  cuefusion::app::runExperimentNavigation)
