// cuefusion experiment h2: VM distance error without and with temporal cues (paper 3.4, H2).
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/BearingTriangulation.h"
#include "Apps/Common/Command.h"
#include "Apps/Common/ObstacleWalk.h"
#include "Apps/Common/PersistentError.h"
#include "Apps/Common/TruthCleanedPercept.h"
#include "Apps/cuefusion/FusionRig.h"
#include "Framework/ConfigPaths.h"
#include "Framework/Math/Pose2DMath.h"
#include "Framework/Parameters.h"

namespace cuefusion::app {
namespace {

using fusion::FusionRig;

/// The track nearest in bearing to the obstacle, if within the gate.
const TrackedObstacle* trackOf(const TrackedObstacles& tracks, const GroundTruthObstacle& o) {
  const TrackedObstacle* best = nullptr;
  double best_difference = 0.15 + std::atan2(o.radius_m, o.distance_m);
  for (const auto& t : tracks.obstacles) {
    const double difference = std::abs(normalizeAngle(t.bearing_rad - o.bearing_rad));
    if (difference <= best_difference) {
      best_difference = difference;
      best = &t;
    }
  }
  return best;
}

/// A statistic of errors in metres as {"mean", "std"} in cm; null where nothing was scored.
nlohmann::json centimetresJson(const fusion::Stat& s) {
  if (s.n == 0) return nullptr;
  return {{"mean", s.mean * 100}, {"std", s.std * 100}};
}

nlohmann::json persistentJson(const PersistentError& e) {
  return {{"trial_bias_rms_cm", e.between_rms * 100},
          {"trial_bias_mean_abs_cm", e.mean_abs_bias * 100},
          {"within_trial_rms_cm", e.within_rms * 100}};
}

void printPersistent(const char* name, const PersistentError& e) {
  std::printf("  %-30s %8.1f %14.1f %19.1f\n", name, e.between_rms * 100, e.mean_abs_bias * 100,
              e.within_rms * 100);
}

int runExperimentH2(const std::vector<std::string>& argv) {
  Arguments args("experiment h2",
                 "Hypothesis H2 (paper 3.4, 4.3): obstacles beyond 1.5 m move randomly while the\n"
                 "robot walks; the VM (MSER-SIFT) distance error without temporal cues (the\n"
                 "measurement) and with them (ObstacleModel on VM alone, Eq. 4), mean +- std of\n"
                 "|error| over every scored frame of every trial.");
  args.standard()
      .option("seed", "N", "seed of the trials", "1")
      .option("trials", "N", "number of trials", "50")
      .option("scenario", "NAME", "config scenario selecting the percept providers")
      .option("obstacle-speed", "MPS",
              "the obstacle's top speed (a new heading and speed up to this every second, the "
              "body turning to face the heading at the walk's turn limit; 0: it stands still, "
              "which isolates Eq. 4 from the obstacle's unobserved motion)",
              "0.15")
      .option("duration-s", "S",
              "length of a trial; frames are scored from 1.5 s on (a longer walk gives Eq. 4 "
              "more parallax)",
              "4");
  if (!args.parse(argv)) return 0;
  const std::filesystem::path root = args.get("config");
  const int seed = args.getInt("seed");
  const int trials = args.getInt("trials");
  const double obstacle_speed_mps = args.getDouble("obstacle-speed");
  const double duration_s = args.getDouble("duration-s");
  if (seed < 0 || trials < 1) throw UsageError("experiment h2: --seed >= 0 and --trials >= 1");
  if (!(obstacle_speed_mps >= 0.0 && obstacle_speed_mps <= 1.0))
    throw UsageError("experiment h2: --obstacle-speed must be in [0, 1] m/s");
  if (!(duration_s >= 2.0 && duration_s <= 20.0))
    throw UsageError("experiment h2: --duration-s must be in [2, 20] s");
  const fusion::PerceptChoice choice =
      fusion::choosePercepts(root, args.has("scenario") ? args.get("scenario") : "");
  if (!choice.fallback_reason.empty())
    std::cerr << "experiment h2: WARNING: NOT THE REAL PERCEPTION MODULES: "
              << choice.fallback_reason << "\n";
  const SchemeErrorModels models =
      loadErrorModels((root / "Learned" / "error_models.yaml").string());

  constexpr double walk_mps = 0.2;
  const int cycles = static_cast<int>(std::lround(duration_s / sim2d::Simulator::kCycle_s));
  constexpr int first_scored = 45;               // after 1.5 s: the tracker has seen a baseline
  constexpr double min_scored_distance_m = 1.5;  // beyond the sonar's range, as in the paper
  // The head looks to the side of the walking direction, so the robot's own motion gives the
  // bearings parallax (walking straight at an obstacle gives none: Eq. 4 degenerates).
  constexpr double head_yaw_rad = 0.9;
  // The obstacle turns as fast as the rig's robots may (its simulator runs the default limits).
  const double obstacle_turn_radps = sim2d::WalkLimits{}.max_turn_radps;
  fusion::MatchLimits limits;
  limits.camera_yaw_rad = head_yaw_rad;
  FusionRig rig(root, choice.config_scenario, choice.source, static_cast<std::uint64_t>(seed), 1,
                walk_mps, head_yaw_rad);
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 104729U + 5U);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const SonarObstaclePercept no_sonar;
  const ColorObstaclePercept no_color;
  std::vector<double> without;
  std::vector<double> bias_corrected;
  std::vector<double> kalman_only;
  std::vector<double> with;
  // The reference of a perfect outlier rejector: the tracker on VM's detection of the obstacle
  // alone, dropped where it is more than this fraction of the distance off (phantoms gone).
  constexpr double gross_relative_error = 0.4;
  std::vector<double> with_cleaned;
  // And what averaging those detections' distances could give if the obstacle's motion were
  // known: at each scored frame, the mean of the trial's bias-corrected cleaned errors so far.
  std::vector<double> known_motion_average;
  // A still obstacle only: every VM bearing of the trial so far, intersected by least squares.
  const bool still = obstacle_speed_mps == 0.0;
  std::vector<double> bearing_only;
  int bearing_only_degenerate = 0;
  // Signed errors per trial: what persists within a trial is the floor of any average of them.
  std::vector<std::vector<double>> measured_by_trial(static_cast<std::size_t>(trials));
  std::vector<std::vector<double>> tracked_by_trial(static_cast<std::size_t>(trials));
  for (int trial = 0; trial < trials; ++trial) {
    Pose2D start;
    start.translation_m = {-3.2, -2.2 + 0.6 * unit(rng)};
    rig.placeRobot(start);
    const double d0 = 2.4 + 1.4 * unit(rng);
    const double b0 = head_yaw_rad - 0.3 + 0.6 * unit(rng);
    rig.placeObstacleRelative(0, {d0 * std::cos(b0), d0 * std::sin(b0)}, 6.2832 * unit(rng));
    rig.step();  // settle the teleports before the tracker starts
    ObstacleModelParameters params;
    if (const auto file = ConfigPaths{root, "", ""}.find("ObstacleModel.yaml"))
      ParameterReader::read(loadYamlFile(file->string()), file->string(), params);
    std::unique_ptr<ObstacleModel> tracker = rig.makeObstacleModel(models, &params);
    ObstacleModelParameters no_cues = params;
    no_cues.temporal_cues = false;
    std::unique_ptr<ObstacleModel> smoother = rig.makeObstacleModel(models, &no_cues);
    std::unique_ptr<ObstacleModel> cleaned_tracker = rig.makeObstacleModel(models, &params);
    FeatureObstaclePercept cleaned_features;
    cleaned_tracker->features.bind(cleaned_features);
    for (auto* m : {tracker.get(), smoother.get(), cleaned_tracker.get()}) {
      m->sonar.bind(no_sonar);  // VM alone
      m->color.bind(no_color);
    }
    TrackedObstacles tracks;
    TrackedObstacles smoothed;
    TrackedObstacles cleaned_tracks;
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
    std::vector<BearingRay> rays;
    double cleaned_error_sum = 0.0;
    int cleaned_errors = 0;
    for (int cycle = 0; cycle < cycles; ++cycle) {
      // The obstacle walks randomly: a new heading and speed (<= 0.15 m/s) every second, its
      // body turning to face the way it walks.
      if (cycle % 30 == 0) {
        const double heading = 6.2832 * unit(rng);
        const double speed = obstacle_speed_mps * unit(rng);
        velocity = speed * Eigen::Vector2d(std::cos(heading), std::sin(heading));
      }
      rig.setObstaclePose(0, walkObstacle(rig.obstaclePose(0), velocity, sim2d::Simulator::kCycle_s,
                                          obstacle_turn_radps));
      rig.step();
      const GroundTruthObstacle* truth = nullptr;
      for (const auto& o : rig.truth().obstacles)
        if (o.id == 1) truth = &o;
      cleaned_features = cleanedByTruth(rig.features(), truth, gross_relative_error);
      if (truth != nullptr && truth->distance_m >= min_scored_distance_m &&
          !cleaned_features.obstacles.empty()) {
        cleaned_error_sum += cleaned_features.obstacles.front().distance_m -
                             models[Scheme::vm].distance.offset - truth->distance_m;
        ++cleaned_errors;
      }
      tracker->update(tracks);
      smoother->update(smoothed);
      cleaned_tracker->update(cleaned_tracks);
      // Before the scored frames only the bearings-alone reference needs VM's matches.
      if (cycle < first_scored && !still) continue;
      const fusion::SchemeFrame vm = fusion::matchVision(Scheme::vm, rig.features().obstacles,
                                                         rig.truth(), rig.cameraRendered(), limits);
      const Pose2D& robot = rig.truth().robot_pose;
      if (still && !vm.matched.empty())
        rays.push_back(
            {robot.translation_m, robot.rotation_rad + vm.matched.front().measured_bearing_rad});
      if (cycle < first_scored) continue;
      if (truth == nullptr || truth->distance_m < min_scored_distance_m) continue;
      if (vm.matched.empty()) continue;  // scored where VM detected the obstacle
      const TrackedObstacle* track = trackOf(tracks, *truth);
      const TrackedObstacle* smooth = trackOf(smoothed, *truth);
      if (track == nullptr || smooth == nullptr) continue;
      const auto& m = vm.matched.front();
      // The learned bias removed, as the tracker removes it.
      const double measured_error =
          m.measured_distance_m - models[Scheme::vm].distance.offset - m.true_distance_m;
      const double tracked_error = track->distance_m - truth->distance_m;
      without.push_back(std::abs(m.measured_distance_m - m.true_distance_m));
      bias_corrected.push_back(std::abs(measured_error));
      kalman_only.push_back(std::abs(smooth->distance_m - truth->distance_m));
      with.push_back(std::abs(tracked_error));
      if (const TrackedObstacle* clean = trackOf(cleaned_tracks, *truth))
        with_cleaned.push_back(std::abs(clean->distance_m - truth->distance_m));
      if (cleaned_errors > 0)
        known_motion_average.push_back(std::abs(cleaned_error_sum / cleaned_errors));
      measured_by_trial[static_cast<std::size_t>(trial)].push_back(measured_error);
      tracked_by_trial[static_cast<std::size_t>(trial)].push_back(tracked_error);
      if (!still) continue;
      if (const auto point = intersectBearings(rays))
        bearing_only.push_back(std::abs((*point - robot.translation_m).norm() - truth->distance_m));
      else
        ++bearing_only_degenerate;
    }
    if ((trial + 1) % 10 == 0)
      std::cerr << "experiment h2: " << trial + 1 << "/" << trials << " trials\n";
  }
  if (with.empty()) throw Error("experiment h2: VM never detected the obstacle; nothing scored");
  const fusion::Stat s_without = fusion::stat(without);
  const fusion::Stat s_with = fusion::stat(with);
  const fusion::Stat s_bias = fusion::stat(bias_corrected);
  const fusion::Stat s_kalman = fusion::stat(kalman_only);
  const fusion::Stat s_cleaned = fusion::stat(with_cleaned);
  const fusion::Stat s_known_motion = fusion::stat(known_motion_average);
  const PersistentError measured_split = splitPersistentError(measured_by_trial);
  const PersistentError tracked_split = splitPersistentError(tracked_by_trial);
  const fusion::Stat s_bearing_only = fusion::stat(bearing_only);
  if (args.has("json")) {
    nlohmann::json j{{"without_cm", centimetresJson(s_without)},
                     {"with_cm", centimetresJson(s_with)},
                     {"bias_corrected_cm", centimetresJson(s_bias)},
                     {"kalman_without_cues_cm", centimetresJson(s_kalman)},
                     {"with_truth_cleaned_vm_cm", centimetresJson(s_cleaned)},
                     {"truth_cleaned_scored_frames", with_cleaned.size()},
                     {"known_motion_average_cm", centimetresJson(s_known_motion)},
                     {"persistent",
                      {{"bias_corrected_measurement", persistentJson(measured_split)},
                       {"with", persistentJson(tracked_split)}}},
                     {"bearing_only_cm", centimetresJson(s_bearing_only)},
                     {"bearing_only_degenerate_frames", bearing_only_degenerate},
                     {"scored_frames", with.size()},
                     {"trials", trials},
                     {"seed", seed},
                     {"obstacle_speed_mps", obstacle_speed_mps},
                     {"duration_s", duration_s},
                     {"config_scenario", choice.config_scenario},
                     {"oracle_fallback", choice.fallback_reason}};
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf(
      "experiment h2 (seed %d, %d trials of %.1f s, %zu scored frames, %s, obstacle <= %.2f "
      "m/s)\n",
      seed, trials, duration_s, with.size(), choice.config_scenario.c_str(), obstacle_speed_mps);
  if (!choice.fallback_reason.empty())
    std::printf("  WARNING: VM is PerceptOracle noise, not MSERSIFTDetector: %s\n",
                choice.fallback_reason.c_str());
  std::printf("  VM distance error                    ours (cm)          paper (cm)\n");
  std::printf("  without temporal cues (measured)   %6.1f +- %5.1f      87.4 +- 45.1\n",
              s_without.mean * 100, s_without.std * 100);
  std::printf("  with temporal cues (Eq. 4 + KF)    %6.1f +- %5.1f      21.7 +- 18.5\n",
              s_with.mean * 100, s_with.std * 100);
  std::printf("  (bias-corrected measurement        %6.1f +- %5.1f)\n", s_bias.mean * 100,
              s_bias.std * 100);
  std::printf("  (Kalman filter, no temporal cues   %6.1f +- %5.1f)\n", s_kalman.mean * 100,
              s_kalman.std * 100);
  if (!with_cleaned.empty())
    std::printf(
        "  (with, on VM cleaned by the truth  %6.1f +- %5.1f: the obstacle's detection alone,\n"
        "   none > %.0f %% off; it bounds what fixing phantoms and gross boxes can gain)\n",
        s_cleaned.mean * 100, s_cleaned.std * 100, gross_relative_error * 100);
  if (!known_motion_average.empty())
    std::printf(
        "  (their average, the motion known    %6.1f +- %5.1f: the mean of the trial's cleaned,\n"
        "   bias-corrected VM errors so far; a filter that knew how the obstacle walks)\n",
        s_known_motion.mean * 100, s_known_motion.std * 100);
  std::printf("  reduction: %.1fx (paper %.1fx; target >= 4x)\n", s_without.mean / s_with.mean,
              87.4 / 21.7);
  std::printf("  signed error by trial (cm)     bias rms   mean |bias|   within-trial rms\n");
  printPersistent("bias-corrected measurement", measured_split);
  printPersistent("with temporal cues", tracked_split);
  std::printf(
      "  (averaging a trial's measurements leaves its bias: the floor without other cues)\n");
  if (still)
    std::printf(
        "  bearings alone (least squares over the trial so far): %.1f +- %.1f cm on %zu frames "
        "(%d too parallel)\n",
        s_bearing_only.mean * 100, s_bearing_only.std * 100, bearing_only.size(),
        bearing_only_degenerate);
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(ExperimentH2, "experiment h2",
                  "H2: VM distance error without and with temporal cues (paper 3.4)",
                  cuefusion::app::runExperimentH2)
