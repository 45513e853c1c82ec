// cuefusion learn error-models: bootstrap learning of the schemes' error models (paper 4.1).
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Apps/cuefusion/FusionRig.h"
#include "Framework/Math/Pose2DMath.h"
#include "Modules/Modeling/ErrorModels/ErrorSampleCsv.h"

namespace cuefusion::app {
namespace {

using fusion::FusionRig;

/// Places robot 0 at a random known pose and 1..3 obstacle robots at random known places.
void placeScene(FusionRig& rig, std::mt19937_64& rng, int obstacles) {
  std::uniform_real_distribution<double> x(-2.5, 2.5);
  std::uniform_real_distribution<double> y(-1.5, 1.5);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Pose2D robot;
  robot.translation_m = {x(rng), y(rng)};
  robot.rotation_rad = angle(rng);
  rig.placeRobot(robot);
  const int count = 1 + static_cast<int>(unit(rng) * obstacles * 0.999);
  std::vector<Eigen::Vector2d> placed;
  for (int k = 0; k < obstacles; ++k) {
    if (k >= count) {
      rig.parkObstacle(k);
      continue;
    }
    // Near obstacles anywhere in the sonar cones, far ones in the camera's view.
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double d = 0.35 + 3.65 * unit(rng);
      const double half = d < 1.6 ? 0.9 : 0.45;
      const double b = -half + 2.0 * half * unit(rng);
      const Eigen::Vector2d p(d * std::cos(b), d * std::sin(b));
      const Eigen::Vector2d field = transformPoint(robot, p);
      bool ok = std::abs(field.x()) < 4.6 && std::abs(field.y()) < 3.2;
      for (const auto& q : placed) ok = ok && (q - p).norm() > 0.6;
      if (!ok) continue;
      placed.push_back(p);
      rig.placeObstacleRelative(k, p, angle(rng));
      break;
    }
    if (placed.size() < static_cast<std::size_t>(k) + 1) rig.parkObstacle(k);
  }
}

nlohmann::json fitJson(const PolynomialErrorModel& m) {
  return {{"degree", m.degree},         {"samples", m.samples},
          {"outliers", m.outliers},     {"converged", m.converged},
          {"offset", m.offset},         {"mean_abs_error", m.mean_abs_error},
          {"train_rmse", m.train_rmse}, {"validation_rmse", m.validation_rmse}};
}

int runLearnErrorModels(const std::vector<std::string>& argv) {
  Arguments args("learn error-models",
                 "Bootstrap learning of the error models (paper 4.1): robot 0 visits known poses\n"
                 "in Sim2D with obstacle robots at known places; each scheme's measured distance\n"
                 "and bearing are compared with the truth, and a polynomial in (d, bearing) of\n"
                 "degree 0-4 (chosen by 5-fold cross-validation) is fitted per scheme and\n"
                 "quantity. Writes CONFIG/Learned/error_models.yaml (same seed, same bytes).");
  args.standard()
      .option("scenario", "NAME",
              "config scenario selecting the percept providers (default: fusion-real, or\n"
              "fusion-oracle when the vision modules' learned files are missing)")
      .option("seed", "N", "seed of the poses and the simulator", "1")
      .option("poses", "N", "known poses to visit", "400")
      .option("outlier-ratio", "R",
              "samples wrong by more than R times the fitted expected error are gross errors\n"
              "(false or swapped detections), refitted without; 0: keep all",
              "4")
      .option("out", "FILE", "write here instead of CONFIG/Learned/error_models.yaml")
      .option("samples", "FILE",
              "also write every training sample as CSV (scheme, quantity, measured distance\n"
              "and bearing, signed error), before outlier rejection");
  if (!args.parse(argv)) return 0;
  const std::filesystem::path root = args.get("config");
  const int seed = args.getInt("seed");
  const int poses = args.getInt("poses");
  const double outlier_ratio = args.getDouble("outlier-ratio");
  if (seed < 0) throw UsageError("learn error-models: --seed must be >= 0");
  if (poses < 20) throw UsageError("learn error-models: --poses must be >= 20");
  if (!(outlier_ratio == 0.0 || outlier_ratio >= 1.0))
    throw UsageError("learn error-models: --outlier-ratio must be 0 or >= 1");
  const fusion::PerceptChoice choice =
      fusion::choosePercepts(root, args.has("scenario") ? args.get("scenario") : "");
  if (!choice.fallback_reason.empty())
    std::cerr << "learn error-models: WARNING: NOT THE REAL PERCEPTION MODULES: "
              << choice.fallback_reason << "\n";

  constexpr int obstacles = 3;
  FusionRig rig(root, choice.config_scenario, choice.source, static_cast<std::uint64_t>(seed),
                obstacles, 0.0);
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 7919U + 17U);
  const fusion::MatchLimits limits;
  std::array<std::vector<ErrorSample>, 3> distance;
  std::array<std::vector<ErrorSample>, 3> bearing;
  for (int pose = 0; pose < poses; ++pose) {
    placeScene(rig, rng, obstacles);
    rig.step();
    const std::array<fusion::SchemeFrame, 3> frames = rig.matchSchemes(limits);
    for (const auto& f : frames)
      for (const auto& m : f.matched) {
        const auto s = static_cast<std::size_t>(m.scheme);
        // An upper bound is not a distance estimate; ObstacleModel does not model it with these.
        if (!m.distance_is_upper_bound)
          distance[s].push_back({m.measured_distance_m, m.measured_bearing_rad,
                                 m.measured_distance_m - m.true_distance_m});
        if (m.scheme != Scheme::us)
          bearing[s].push_back({m.measured_distance_m, m.measured_bearing_rad,
                                normalizeAngle(m.measured_bearing_rad - m.true_bearing_rad)});
      }
    if ((pose + 1) % 50 == 0)
      std::cerr << "learn error-models: " << pose + 1 << "/" << poses << " poses\n";
  }

  if (args.has("samples")) {
    const std::string path = args.get("samples");
    std::ofstream csv(path);
    if (!csv) throw Error(path + ": cannot write");
    writeErrorSampleCsvHeader(csv);
    for (Scheme s : all_schemes) {
      const auto i = static_cast<std::size_t>(s);
      writeErrorSampleCsvRows(csv, schemeName(s), "distance", distance[i]);
      if (s != Scheme::us) writeErrorSampleCsvRows(csv, schemeName(s), "bearing", bearing[i]);
    }
    if (!csv.flush()) throw Error(path + ": write failed");
  }

  SchemeErrorModels models;
  for (Scheme s : all_schemes) {
    const auto i = static_cast<std::size_t>(s);
    if (distance[i].size() < 20)
      throw Error(std::string("learn error-models: only ") + std::to_string(distance[i].size()) +
                  " matched " + schemeName(s) + " measurements (need 20); is the scheme running?");
    models[s].distance = fitErrorModelRobust(distance[i], outlier_ratio);
    if (s != Scheme::us) models[s].bearing = fitErrorModelRobust(bearing[i], outlier_ratio);
  }
  models.provenance["command"] = "cuefusion learn error-models";
  models.provenance["config_scenario"] = choice.config_scenario;
  models.provenance["seed"] = std::to_string(seed);
  models.provenance["poses"] = std::to_string(poses);
  models.provenance["percepts"] = choice.source == fusion::PerceptSource::real
                                      ? "real modules (SonarModel, ColorMap, MSERSIFTDetector)"
                                      : "ORACLE FALLBACK: " + choice.fallback_reason;
  const std::filesystem::path out = args.has("out") ? std::filesystem::path(args.get("out"))
                                                    : root / "Learned" / "error_models.yaml";
  saveErrorModels(out.string(), models);

  if (args.has("json")) {
    nlohmann::json j{{"out", out.string()},
                     {"seed", seed},
                     {"config_scenario", choice.config_scenario},
                     {"oracle_fallback", choice.fallback_reason}};
    for (Scheme s : all_schemes) {
      j["schemes"][schemeName(s)]["distance"] = fitJson(models[s].distance);
      j["schemes"][schemeName(s)]["bearing"] =
          models[s].bearing ? fitJson(*models[s].bearing) : nlohmann::json(nullptr);
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "learn error-models (seed " << seed << ", " << poses << " poses, "
            << choice.config_scenario << ") wrote " << out.string() << "\n";
  if (!choice.fallback_reason.empty())
    std::cout << "  WARNING: VC and VM are PerceptOracle noise, not the real modules: "
              << choice.fallback_reason << "\n";
  std::cout << "  scheme quantity  samples outliers degree  bias      mean|e|   train rmse  cv "
               "rmse\n";
  auto row = [](const char* scheme, const char* quantity, const PolynomialErrorModel& m,
                double scale, const char* unit) {
    std::printf("  %-6s %-9s %7d %8d %6d  %+7.2f%s  %6.2f%s  %7.2f%s  %7.2f%s\n", scheme, quantity,
                m.samples, m.outliers, m.degree, m.offset * scale, unit, m.mean_abs_error * scale,
                unit, m.train_rmse * scale, unit, m.validation_rmse * scale, unit);
    if (!m.converged)
      std::printf("  WARNING: %s %s: gross-error rejection did not settle; last fit kept\n", scheme,
                  quantity);
  };
  for (Scheme s : all_schemes) {
    row(schemeName(s), "distance", models[s].distance, 100.0, "cm");
    if (models[s].bearing) row(schemeName(s), "bearing", *models[s].bearing, 57.29578, "°");
  }
  std::cout << std::flush;
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(LearnErrorModels, "learn error-models",
                  "bootstrap-learn the schemes' error models in Sim2D (paper 4.1)",
                  cuefusion::app::runLearnErrorModels)
