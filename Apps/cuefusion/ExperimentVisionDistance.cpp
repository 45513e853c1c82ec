// cuefusion experiment vm-distance / vc-distance: how well MSERSIFTDetector (scheme VM) or
// ColorMap (scheme VC) localises the robots of rendered images whose truth is known (distance
// and bearing of every visible robot).
#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Framework/Math/CameraGeometry.h"
#include "Framework/Math/Pose2DMath.h"
#include "Modules/Perception/Color/ColorTable.h"
#include "Modules/Perception/ColorMap/ColorMap.h"
#include "Modules/Perception/Features/DescriptorDatabase.h"
#include "Modules/Perception/MSERSIFTDetector/MSERSIFTDetector.h"
#include "Modules/Perception/VisionLearning/VisionBootstrap.h"

namespace cuefusion::app {
namespace {

struct Errors {
  std::vector<double> distance;  ///< measured - true, m
  std::vector<double> bearing;   ///< measured - true, rad
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  return v[i];
}

nlohmann::json summary(const std::vector<double>& e, double scale) {
  std::vector<double> a;
  a.reserve(e.size());
  for (double x : e) a.push_back(std::abs(x));
  const vision::Stat s = vision::statOf(e);
  const vision::Stat m = vision::statOf(a);
  return {{"n", e.size()},
          {"bias", s.mean * scale},
          {"std", s.std * scale},
          {"mean_abs", m.mean * scale},
          {"std_abs", m.std * scale},
          {"median_abs", quantile(a, 0.5) * scale},
          {"p90_abs", quantile(a, 0.9) * scale},
          {"max_abs", quantile(a, 1.0) * scale}};
}

/// One scheme's detector over rendered samples: fills the percept's obstacles of one image.
using DetectFn = std::function<std::vector<ImageObstacle>(const vision::VisionSample&)>;

int runDistance(const std::string& scheme, const std::vector<std::string>& argv) {
  const std::string name = "experiment " + scheme + "-distance";
  const bool vm = scheme == "vm";
  Arguments args(
      name, vm ? "Scheme VM's localisation against the truth: MSERSIFTDetector (learned database\n"
                 "from Config/Learned) on the rendered images with obstacles of the validation or\n"
                 "test set; every detection is matched to the visible robot nearest in bearing\n"
                 "(gate 0.12 rad + the robot's half-width) and its distance and bearing errors\n"
                 "(to the robot's centre) are summarised."
               : "Scheme VC's localisation against the truth: ColorMap "
                 "(CONFIG/Default/ColorMap.yaml, the\n"
                 "learned colour map) on the rendered images with obstacles of the validation or\n"
                 "test set, matched and summarised as vm-distance does.");
  args.standard()
      .option("seed", "N", "seed of the image set (as learn vision / the experiments)", "1")
      .option("set", "NAME", "validation (50 images) or test (150 images)", "test")
      .flag("verbose", "one line per detection");
  if (vm)
    args.option("database", "FILE",
                "MSER-SIFT database (default: CONFIG/Learned/mser_sift_database.bin)");
  if (!args.parse(argv)) return 0;
  const int seed = args.getInt("seed");
  if (seed < 0) throw UsageError(name + ": --seed must be >= 0");
  const std::string set = args.get("set");
  vision::DatasetSpec spec;
  if (set == "test")
    spec = vision::testSpec(static_cast<std::uint64_t>(seed));
  else if (set == "validation")
    spec = vision::validationSpec(static_cast<std::uint64_t>(seed));
  else
    throw UsageError(name + ": --set must be validation or test");
  spec.without_obstacles = 0;
  spec.masks = false;
  const auto samples = vision::renderDataset(spec);

  const std::filesystem::path learned = std::filesystem::path(args.get("config")) / "Learned";
  const bool verbose = args.has("verbose");
  CameraImage image;
  CameraMatrix camera;
  MSERSIFTDetector vm_detector;
  ColorMap vc_detector;
  DetectFn detect;
  auto bindView = [&](const vision::VisionSample& s) {
    image.bgr = s.bgr;
    camera.camera_to_robot =
        cameraToRobot(s.view.kinematics, s.view.head_yaw_rad, s.view.head_pitch_rad);
    camera.valid = true;
  };
  if (vm) {
    std::filesystem::path db_file = learned / "mser_sift_database.bin";
    if (args.has("database")) db_file = args.get("database");
    auto database = features::DescriptorDatabase::load(db_file);
    const features::BoxCalibration calibration = database.calibration;
    vm_detector.setDatabase(std::move(database), db_file.string());
    if (verbose)
      std::printf(
          "box calibration (%d pairs): height x%.3f width x%.3f centre %+.3f bottom %+.3f\n",
          calibration.samples, calibration.height_ratio, calibration.width_ratio,
          calibration.center_x_offset, calibration.bottom_offset);
    detect = [&](const vision::VisionSample& s) {
      bindView(s);
      vm_detector.image.bind(image);
      vm_detector.info.bind(s.view.info);
      vm_detector.camera.bind(camera);
      FeatureObstaclePercept percept;
      vm_detector.update(percept);
      return percept.obstacles;
    };
  } else {
    const std::filesystem::path yaml =
        std::filesystem::path(args.get("config")) / "Default" / "ColorMap.yaml";
    if (std::filesystem::exists(yaml)) vc_detector.loadParameters(YAML::LoadFile(yaml), yaml);
    vc_detector.setTable(ColorTable::load(learned / vc_detector.parameters().table_file));
    detect = [&](const vision::VisionSample& s) {
      bindView(s);
      vc_detector.image.bind(image);
      vc_detector.camera_info.bind(s.view.info);
      vc_detector.camera_matrix.bind(camera);
      ColorObstaclePercept percept;
      vc_detector.update(percept);
      return percept.obstacles;
    };
  }
  Errors errors;
  int detections = 0, unmatched = 0, duplicates = 0, targets = 0, targets_found = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const vision::VisionSample& s = samples[i];
    const std::vector<ImageObstacle> obstacles = detect(s);
    std::vector<bool> found(s.robots.size(), false);
    for (const ImageObstacle& d : obstacles) {
      ++detections;
      int best = -1;
      double best_difference = 1e9;
      for (std::size_t r = 0; r < s.robots.size(); ++r) {
        const GroundTruthObstacle& o = s.robots[r];
        const double half = std::atan2(std::max(o.radius_m, 0.05), std::max(o.distance_m, 0.1));
        const double difference = std::abs(normalizeAngle(d.bearing_rad - o.bearing_rad));
        if (difference <= 0.12 + half && difference < best_difference) {
          best_difference = difference;
          best = static_cast<int>(r);
        }
      }
      if (best < 0) {
        ++unmatched;
        if (verbose)
          std::printf("image %3zu unmatched box %d,%d %dx%d d=%.2f b=%.3f score %.0f\n", i, d.x_px,
                      d.y_px, d.width_px, d.height_px, d.distance_m, d.bearing_rad, d.score);
        continue;
      }
      if (found[static_cast<std::size_t>(best)]) {
        ++duplicates;
        continue;
      }
      found[static_cast<std::size_t>(best)] = true;
      const GroundTruthObstacle& o = s.robots[static_cast<std::size_t>(best)];
      errors.distance.push_back(d.distance_m - o.distance_m);
      errors.bearing.push_back(normalizeAngle(d.bearing_rad - o.bearing_rad));
      if (verbose) {
        // The ground distance of the box's bottom row, to compare with the scheme's estimate.
        const auto feet = imageToPlane(camera.camera_to_robot, s.view.info,
                                       {d.x_px + 0.5 * d.width_px, d.y_px + d.height_px}, 0.0);
        std::printf(
            "image %3zu box %d,%d %dx%d truth box %d,%d %dx%d vis %.2f: d %.2f true %.2f (%+.2f) "
            "feet %.2f b %+.3f true %+.3f score %.0f\n",
            i, d.x_px, d.y_px, d.width_px, d.height_px, o.box_x_px, o.box_y_px, o.box_width_px,
            o.box_height_px, o.visible_fraction, d.distance_m, o.distance_m,
            d.distance_m - o.distance_m, feet ? feet->head<2>().norm() : -1.0, d.bearing_rad,
            o.bearing_rad, d.score);
      }
    }
    for (std::size_t t = 0; t < s.robots.size(); ++t) {
      const GroundTruthObstacle& o = s.robots[t];
      if (o.visible_fraction < spec.min_visible_fraction ||
          o.box_height_px < spec.min_box_height_px)
        continue;
      ++targets;
      targets_found += found[t] ? 1 : 0;
    }
  }
  nlohmann::json j{{"experiment", scheme + "-distance"},
                   {"set", set},
                   {"seed", seed},
                   {"images", samples.size()},
                   {"detections", detections},
                   {"unmatched", unmatched},
                   {"duplicates", duplicates},
                   {"targets", targets},
                   {"targets_found", targets_found},
                   {"distance_cm", summary(errors.distance, 100.0)},
                   {"bearing_deg", summary(errors.bearing, 180.0 / 3.14159265358979)}};
  if (vm)
    j["implausible_groups"] = vm_detector.counters().implausible;
  else {
    j["implausible_robots"] = vc_detector.implausibleRobots();
    j["illumination_corrected_images"] = vc_detector.illuminationCorrectedFrames();
    j["images_without_field_for_illumination"] = vc_detector.framesWithoutFieldForIllumination();
  }
  if (args.has("json")) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf(
      "%s on %zu %s images with obstacles (seed %d): %d detections, %d matched, %d with no "
      "robot in bearing, %d second detections of a robot; %d of %d targets found\n",
      vm ? "VM" : "VC", samples.size(), set.c_str(), seed, detections,
      static_cast<int>(errors.distance.size()), unmatched, duplicates, targets_found, targets);
  if (vm)
    std::printf("  obstacle groups not located as implausible: %ld\n",
                vm_detector.counters().implausible);
  else
    std::printf(
        "  robot candidates dropped as implausible: %ld; images corrected for the lighting: %ld, "
        "with too little field to tell: %ld\n",
        vc_detector.implausibleRobots(), vc_detector.illuminationCorrectedFrames(),
        vc_detector.framesWithoutFieldForIllumination());
  for (const char* key : {"distance_cm", "bearing_deg"}) {
    const auto& q = j[key];
    std::printf(
        "  %-11s bias %+7.1f  std %6.1f  |e| %6.1f ± %6.1f  median %6.1f  p90 %6.1f  max %7.1f\n",
        key, q["bias"].get<double>(), q["std"].get<double>(), q["mean_abs"].get<double>(),
        q["std_abs"].get<double>(), q["median_abs"].get<double>(), q["p90_abs"].get<double>(),
        q["max_abs"].get<double>());
  }
  return 0;
}

int runVmDistance(const std::vector<std::string>& argv) { return runDistance("vm", argv); }
int runVcDistance(const std::vector<std::string>& argv) { return runDistance("vc", argv); }

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(ExperimentVmDistance, "experiment vm-distance",
                  "scheme VM's distance and bearing errors on rendered images with known truth",
                  cuefusion::app::runVmDistance)
CUEFUSION_COMMAND(ExperimentVcDistance, "experiment vc-distance",
                  "scheme VC's distance and bearing errors on rendered images with known truth",
                  cuefusion::app::runVcDistance)
