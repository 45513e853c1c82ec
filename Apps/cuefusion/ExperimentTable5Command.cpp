// cuefusion experiment table5: distance error, bearing error and detection accuracy of US, VC,
// VM and US+VC+VM (paper Table 5, H3).
#include <array>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Apps/cuefusion/FusionRig.h"
#include "Framework/Math/Pose2DMath.h"

namespace cuefusion::app {
namespace {

using fusion::FusionRig;

/// Per scheme (US, VC, VM, fused): errors of matched estimates and per-frame correctness.
struct SchemeScore {
  std::vector<double> distance_m;
  std::vector<double> bearing_rad;
  int frames = 0;
  int correct = 0;             ///< the paper's per-image detection accuracy (SchemeFrame::correct)
  int complete = 0;            ///< stricter: every expected obstacle and nothing else
  int correct_all_tracks = 0;  ///< fused only: tentative tracks counted as detections too
  /// Single schemes only: |distance error| of the scheme and of the fused track on the same
  /// obstacle in the same frame (the fair comparison: each scheme sees other obstacles).
  std::vector<double> paired_scheme_m;
  std::vector<double> paired_fused_m;
};

/// A fused track's error on one obstacle.
struct TrackError {
  int obstacle_id = 0;
  double distance_m = 0.0;
  double bearing_rad = 0.0;
};

/// Matches the tracks (only the confirmed ones when confirmed_only) against the obstacles any
/// scheme should see. A track matches an obstacle within a fixed distance gate and a bearing
/// gate widened by the track's own bearing uncertainty (a sonar-only track knows its bearing
/// only as a cone, as the sonar scheme is scored).
fusion::SchemeFrame matchTracks(const TrackedObstacles& tracks, const GroundTruth& truth,
                                bool camera_rendered, const fusion::MatchLimits& limits,
                                bool confirmed_only, std::vector<TrackError>& errors) {
  fusion::SchemeFrame frame;
  std::vector<int> expected;
  for (const auto& o : truth.obstacles)
    if (fusion::visionExpected(o, camera_rendered, limits) || fusion::sonarExpected(o, limits))
      expected.push_back(o.id);
  frame.expected = static_cast<int>(expected.size());
  std::vector<int> found;
  for (const auto& t : tracks.obstacles) {
    if (confirmed_only && !t.confirmed) continue;
    const GroundTruthObstacle* best = nullptr;
    double best_cost = 1e9;
    for (const auto& o : truth.obstacles) {
      if (!o.is_robot) continue;
      const double db = std::abs(normalizeAngle(t.bearing_rad - o.bearing_rad));
      const double dd = std::abs(t.distance_m - o.distance_m);
      if (db > 0.2 + std::atan2(o.radius_m, o.distance_m) + 2.58 * t.bearing_std_rad ||
          dd > 0.4 + 0.25 * o.distance_m)
        continue;
      if (db + dd < best_cost) {
        best_cost = db + dd;
        best = &o;
      }
    }
    if (best == nullptr) {
      ++frame.false_positives;
      continue;
    }
    if (std::find(found.begin(), found.end(), best->id) != found.end()) {
      ++frame.false_positives;  // a second track on one obstacle
      continue;
    }
    found.push_back(best->id);
    if (std::find(expected.begin(), expected.end(), best->id) != expected.end()) {
      ++frame.expected_found;
      errors.push_back({best->id, t.distance_m - best->distance_m,
                        normalizeAngle(t.bearing_rad - best->bearing_rad)});
    }
  }
  return frame;
}

nlohmann::json statJson(const std::vector<double>& v, double scale) {
  if (v.empty()) return nullptr;
  const fusion::Stat s = fusion::stat(v);
  return {{"mean", s.mean * scale}, {"std", s.std * scale}};
}

int runExperimentTable5(const std::vector<std::string>& argv) {
  Arguments args(
      "experiment table5",
      "Table 5 (H3): obstacle robots at 20 positions per trial perform small\n"
      "displacements while robot 0 walks; distance and bearing errors (|error|, mean +-\n"
      "std) of US, VC, VM (after the learned bias) and of ObstacleModel's fused tracks,\n"
      "and each scheme's per-image detection accuracy.");
  args.standard()
      .option("seed", "N", "seed of the trials", "1")
      .option("trials", "N", "number of trials", "15")
      .option("positions", "N", "obstacle positions per trial", "20")
      .option("scenario", "NAME", "config scenario selecting the percept providers");
  if (!args.parse(argv)) return 0;
  const std::filesystem::path root = args.get("config");
  const int seed = args.getInt("seed");
  const int trials = args.getInt("trials");
  const int positions = args.getInt("positions");
  if (seed < 0 || trials < 1 || positions < 1)
    throw UsageError("experiment table5: --seed >= 0, --trials >= 1, --positions >= 1");
  const fusion::PerceptChoice choice =
      fusion::choosePercepts(root, args.has("scenario") ? args.get("scenario") : "");
  if (!choice.fallback_reason.empty())
    std::cerr << "experiment table5: WARNING: NOT THE REAL PERCEPTION MODULES: "
              << choice.fallback_reason << "\n";
  const SchemeErrorModels models =
      loadErrorModels((root / "Learned" / "error_models.yaml").string());

  constexpr int obstacles = 2;
  constexpr int cycles = 12;  // per position
  constexpr int first_scored = 4;
  FusionRig rig(root, choice.config_scenario, choice.source, static_cast<std::uint64_t>(seed),
                obstacles, 0.15);
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 15485863U + 3U);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const fusion::MatchLimits limits;
  std::array<SchemeScore, 4> score;  // us, vc, vm, fused
  for (int trial = 0; trial < trials; ++trial) {
    for (int position = 0; position < positions; ++position) {
      // Robot 0 walks from one of a fixed set of start poses; 1-2 obstacles at random known
      // places (a third of them near enough for the sonar) move at constant velocity.
      Pose2D start;
      start.translation_m = {-3.2, -1.2 + 0.6 * (position % 5)};
      rig.placeRobot(start);
      const int count = unit(rng) < 0.5 ? 1 : 2;
      std::array<Eigen::Vector2d, obstacles> velocity{};
      std::vector<Eigen::Vector2d> placed;
      for (int k = 0; k < obstacles; ++k) {
        if (k >= count) {
          rig.parkObstacle(k);
          continue;
        }
        for (int attempt = 0; attempt < 20; ++attempt) {
          const bool near = unit(rng) < 0.35;
          const double d = near ? 0.5 + 0.9 * unit(rng) : 0.6 + 2.9 * unit(rng);
          const double b = (near ? 0.8 : 0.38) * (2.0 * unit(rng) - 1.0);
          const Eigen::Vector2d p(d * std::cos(b), d * std::sin(b));
          bool ok = true;
          for (const auto& q : placed) ok = ok && (q - p).norm() > 0.7;
          if (!ok) continue;
          placed.push_back(p);
          rig.placeObstacleRelative(k, p, 6.2832 * unit(rng));
          const double heading = 6.2832 * unit(rng);
          velocity[static_cast<std::size_t>(k)] =
              0.1 * unit(rng) * Eigen::Vector2d(std::cos(heading), std::sin(heading));
          break;
        }
        if (placed.size() < static_cast<std::size_t>(k) + 1) rig.parkObstacle(k);
      }
      rig.step();  // settle the teleports
      std::unique_ptr<ObstacleModel> tracker = rig.makeObstacleModel(models);
      TrackedObstacles tracks;
      for (int cycle = 0; cycle < cycles; ++cycle) {
        for (int k = 0; k < count; ++k) {
          Pose2D pose = rig.obstaclePose(k);
          pose.translation_m += velocity[static_cast<std::size_t>(k)] * sim2d::Simulator::kCycle_s;
          rig.setObstaclePose(k, pose);
        }
        rig.step();
        tracker->update(tracks);
        if (cycle < first_scored) continue;
        const GroundTruth& truth = rig.truth();
        std::vector<TrackError> errors;
        std::vector<TrackError> unused;
        const fusion::SchemeFrame fused =
            matchTracks(tracks, truth, rig.cameraRendered(), limits, true, errors);
        const bool all_tracks_correct =
            matchTracks(tracks, truth, rig.cameraRendered(), limits, false, unused).correct();
        score[3].correct_all_tracks += all_tracks_correct ? 1 : 0;
        const std::array<fusion::SchemeFrame, 3> single = rig.matchSchemes(limits);
        for (std::size_t s = 0; s < 3; ++s) {
          auto& sc = score[s];
          ++sc.frames;
          sc.correct += single[s].correct() ? 1 : 0;
          sc.complete += single[s].complete() ? 1 : 0;
          for (const auto& m : single[s].matched) {
            const SchemeErrorModel& model = models[m.scheme];
            const double error =
                std::abs(m.measured_distance_m - model.distance.offset - m.true_distance_m);
            sc.distance_m.push_back(error);
            if (model.bearing && m.scheme != Scheme::us)
              sc.bearing_rad.push_back(std::abs(normalizeAngle(
                  m.measured_bearing_rad - model.bearing->offset - m.true_bearing_rad)));
            const auto track = std::find_if(errors.begin(), errors.end(), [&](const TrackError& e) {
              return e.obstacle_id == m.obstacle_id;
            });
            if (track == errors.end()) continue;
            sc.paired_scheme_m.push_back(error);
            sc.paired_fused_m.push_back(std::abs(track->distance_m));
          }
        }
        ++score[3].frames;
        score[3].correct += fused.correct() ? 1 : 0;
        score[3].complete += fused.complete() ? 1 : 0;
        for (const auto& e : errors) {
          score[3].distance_m.push_back(std::abs(e.distance_m));
          score[3].bearing_rad.push_back(std::abs(e.bearing_rad));
        }
      }
    }
    std::cerr << "experiment table5: " << trial + 1 << "/" << trials << " trials\n";
  }

  const std::array<const char*, 4> keys{"us", "vc", "vm", "fused"};
  const std::array<const char*, 4> names{"Ultrasound (US)", "Vision-Color (VC)", "MSER-SIFT (VM)",
                                         "US + VC + VM"};
  const std::array<const char*, 4> paper{
      "6.5 +- 3.6    -            70.0", "17.5 +- 8.7   8.5 +- 4.0   81.5",
      "87.4 +- 45.1  1.8 +- 1.5   86.1", "9.0 +- 4.9    4.8 +- 4.1   92.4"};
  if (args.has("json")) {
    nlohmann::json j{{"seed", seed},
                     {"trials", trials},
                     {"positions", positions},
                     {"images", score[3].frames},
                     {"config_scenario", choice.config_scenario},
                     {"oracle_fallback", choice.fallback_reason}};
    for (std::size_t s = 0; s < 4; ++s) {
      const auto& sc = score[s];
      j["schemes"][keys[s]] = {
          {"distance_cm", statJson(sc.distance_m, 100.0)},
          {"bearing_deg", s == 0 ? nlohmann::json(nullptr) : statJson(sc.bearing_rad, 57.29578)},
          {"accuracy", sc.frames > 0 ? static_cast<double>(sc.correct) / sc.frames : 0.0},
          {"accuracy_all_obstacles",
           sc.frames > 0 ? static_cast<double>(sc.complete) / sc.frames : 0.0},
          {"accuracy_tentative_tracks_too",
           s == 3 && sc.frames > 0
               ? nlohmann::json(static_cast<double>(sc.correct_all_tracks) / sc.frames)
               : nlohmann::json(nullptr)},
          {"measurements", sc.distance_m.size()}};
      if (s < 3)
        j["schemes"][keys[s]]["paired_with_fused"] = {
            {"scheme_distance_cm", statJson(sc.paired_scheme_m, 100.0)},
            {"fused_distance_cm", statJson(sc.paired_fused_m, 100.0)},
            {"pairs", sc.paired_scheme_m.size()}};
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("experiment table5 (seed %d, %d trials x %d positions, %d images, %s)\n", seed,
              trials, positions, score[3].frames, choice.config_scenario.c_str());
  if (!choice.fallback_reason.empty())
    std::printf("  WARNING: VC and VM are PerceptOracle noise, not the real modules: %s\n",
                choice.fallback_reason.c_str());
  std::printf("  %-18s %-15s %-13s %-9s %-9s | paper: distance  bearing  accuracy\n", "scheme",
              "distance (cm)", "bearing (°)", "acc. (%)", "all (%)");
  for (std::size_t s = 0; s < 4; ++s) {
    const auto& sc = score[s];
    const fusion::Stat d = fusion::stat(sc.distance_m);
    const fusion::Stat b = fusion::stat(sc.bearing_rad);
    char bearing[32] = "-";
    if (s != 0 && b.n > 0)
      std::snprintf(bearing, sizeof bearing, "%.1f +- %.1f", b.mean * 57.29578, b.std * 57.29578);
    std::printf("  %-18s %5.1f +- %-6.1f %-13s %5.1f     %5.1f     | %s\n", names[s], d.mean * 100,
                d.std * 100, bearing, sc.frames ? 100.0 * sc.correct / sc.frames : 0.0,
                sc.frames ? 100.0 * sc.complete / sc.frames : 0.0, paper[s]);
  }
  std::printf("  same obstacle, same frame (distance |error|, cm): scheme vs its fused track\n");
  for (std::size_t s = 0; s < 3; ++s) {
    const fusion::Stat a = fusion::stat(score[s].paired_scheme_m);
    const fusion::Stat b = fusion::stat(score[s].paired_fused_m);
    std::printf("  %-18s %5.1f +- %-6.1f fused %5.1f +- %-6.1f (%zu pairs)\n", names[s],
                a.mean * 100, a.std * 100, b.mean * 100, b.std * 100, a.n);
  }
  std::printf(
      "  acc.: the paper's per-image detection accuracy (an obstacle detected where one is,\n"
      "  nothing reported where none is); all: every expected obstacle and nothing else.\n"
      "  US + VC + VM counts ObstacleModel's confirmed tracks (>= confirmed_updates updates, what\n"
      "  the walker acts on); with its tentative tracks too, acc. is %.1f %%.\n",
      score[3].frames ? 100.0 * score[3].correct_all_tracks / score[3].frames : 0.0);
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(ExperimentTable5, "experiment table5",
                  "Table 5: errors and accuracy of US, VC, VM and US+VC+VM (paper H3)",
                  cuefusion::app::runExperimentTable5)
