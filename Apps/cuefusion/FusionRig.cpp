#include "Apps/cuefusion/FusionRig.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "Framework/ConfigPaths.h"
#include "Framework/Math/Pose2DMath.h"
#include "Framework/Parameters.h"

namespace cuefusion::app::fusion {
namespace {

double angularHalfWidth(const GroundTruthObstacle& o) {
  return std::atan2(std::max(o.radius_m, 0.05), std::max(o.distance_m, 0.1));
}

double surfaceDistance(const GroundTruthObstacle& o) {
  return std::max(0.0, o.distance_m - o.radius_m);
}

bool inCone(double bearing_rad, double half_width_rad, double axis_rad, double half_cone_rad) {
  return std::abs(normalizeAngle(bearing_rad - axis_rad)) <= half_cone_rad + half_width_rad;
}

}  // namespace

bool visionExpected(const GroundTruthObstacle& o, bool camera_rendered, const MatchLimits& limits) {
  if (!o.is_robot) return false;
  if (o.distance_m > limits.vision_max_range_m || o.distance_m < 0.3) return false;
  if (std::abs(normalizeAngle(o.bearing_rad - limits.camera_yaw_rad)) > limits.camera_half_fov_rad)
    return false;
  return !camera_rendered ||
         (o.in_view && o.visible_fraction >= limits.vision_min_visible_fraction);
}

bool sonarExpected(const GroundTruthObstacle& o, const MatchLimits& limits) {
  if (!o.is_robot || surfaceDistance(o) > limits.sonar_max_range_m) return false;
  const double w = angularHalfWidth(o);
  return inCone(o.bearing_rad, w, limits.sonar_axis_rad, limits.sonar_half_cone_rad) ||
         inCone(o.bearing_rad, w, -limits.sonar_axis_rad, limits.sonar_half_cone_rad);
}

SchemeFrame matchVision(Scheme scheme, const std::vector<ImageObstacle>& detections,
                        const GroundTruth& truth, bool camera_rendered, const MatchLimits& limits) {
  SchemeFrame frame;
  std::set<int> expected;
  for (const auto& o : truth.obstacles)
    if (visionExpected(o, camera_rendered, limits)) expected.insert(o.id);
  frame.expected = static_cast<int>(expected.size());
  std::set<int> found;
  for (const auto& d : detections) {
    const GroundTruthObstacle* best = nullptr;
    double best_difference = 1e9;
    for (const auto& o : truth.obstacles) {
      if (!o.is_robot) continue;
      const double difference = std::abs(normalizeAngle(d.bearing_rad - o.bearing_rad));
      if (difference > limits.vision_bearing_gate_rad + angularHalfWidth(o)) continue;
      if (difference < best_difference) {
        best_difference = difference;
        best = &o;
      }
    }
    if (best == nullptr || found.contains(best->id)) {
      ++frame.false_positives;
      continue;
    }
    found.insert(best->id);
    frame.matched.push_back({scheme, best->id, d.distance_m, d.bearing_rad, best->distance_m,
                             best->bearing_rad, d.distance_is_upper_bound});
  }
  for (int id : found) frame.expected_found += expected.contains(id) ? 1 : 0;
  return frame;
}

SchemeFrame matchSonar(const SonarObstaclePercept& percept, const GroundTruth& truth,
                       const MatchLimits& limits) {
  SchemeFrame frame;
  std::set<int> expected;
  for (const auto& o : truth.obstacles)
    if (sonarExpected(o, limits)) expected.insert(o.id);
  // The sonar reports the nearest echo only: one expected obstacle at most.
  frame.expected = expected.empty() ? 0 : 1;
  if (!percept.valid) return frame;
  const GroundTruthObstacle* nearest = nullptr;
  for (const auto& o : truth.obstacles) {
    if (!o.is_robot) continue;
    const double w = angularHalfWidth(o);
    const bool left = inCone(o.bearing_rad, w, limits.sonar_axis_rad, limits.sonar_half_cone_rad);
    const bool right = inCone(o.bearing_rad, w, -limits.sonar_axis_rad, limits.sonar_half_cone_rad);
    const bool seen = percept.side == SonarObstaclePercept::Side::left    ? left
                      : percept.side == SonarObstaclePercept::Side::right ? right
                                                                          : (left || right);
    if (!seen) continue;
    if (nearest == nullptr || surfaceDistance(o) < surfaceDistance(*nearest)) nearest = &o;
  }
  if (nearest == nullptr ||
      std::abs(percept.distance_m - surfaceDistance(*nearest)) > limits.sonar_distance_gate_m) {
    ++frame.false_positives;
    return frame;
  }
  frame.matched.push_back({Scheme::us, nearest->id, percept.distance_m, percept.bearing_rad,
                           nearest->distance_m, nearest->bearing_rad});
  if (expected.contains(nearest->id)) frame.expected_found = 1;
  return frame;
}

FusionRig::FusionRig(const std::filesystem::path& config_root, const std::string& config_scenario,
                     PerceptSource source, std::uint64_t seed, int obstacles, double walk_speed_mps,
                     double head_yaw_rad)
    : config_root_(config_root), source_(source) {
  sim2d::ScenarioSettings s;
  s.name = "fusion-rig";
  s.description = "robot 0 among obstacle robots at known places";
  s.seed = seed;
  s.duration_s = 1e9;
  s.ball.enabled = false;
  s.camera.enabled = source == PerceptSource::real;
  sim2d::RobotSettings robot;
  robot.id = 0;
  robot.team = "red";
  robot.pose = {-3.0, 0.0, 0.0};
  robot.cognition = true;
  robot.head_pitch_rad = 0.3;
  robot.head_yaw_rad = head_yaw_rad;
  if (walk_speed_mps > 0.0) {
    robot.controller.type = "go_to_target";
    robot.controller.speed_mps = walk_speed_mps;
    robot.has_target = true;
    robot.target = {4.4, 0.0, 0.2};
  } else {
    robot.controller.type = "stand";
  }
  s.robots.push_back(robot);
  for (int k = 0; k < obstacles; ++k) {
    sim2d::RobotSettings o;
    o.id = k + 1;
    o.team = k % 2 == 0 ? "blue" : "red";
    o.pose = {-3.8 - 0.45 * k, 0.0, 0.0};
    o.controller.type = "stand";
    s.robots.push_back(o);
  }
  sim2d::SimulatorOptions options;
  options.config_root = config_root;
  options.config_scenario = config_scenario;
  options.seed = seed;
  options.camera = source == PerceptSource::real;
  sim_ = std::make_unique<sim2d::Simulator>(s, options);
}

FusionRig::~FusionRig() = default;

void FusionRig::placeRobot(const Pose2D& pose) { sim_->setRobotPose(0, pose); }

void FusionRig::placeObstacleRelative(int k, const Eigen::Vector2d& position_robot_m,
                                      double facing_rad) {
  const Pose2D robot = sim_->robotPose(0);
  Pose2D pose;
  pose.translation_m = transformPoint(robot, position_robot_m);
  pose.rotation_rad = facing_rad;
  sim_->setRobotPose(k + 1, pose);
}

void FusionRig::parkObstacle(int k) { placeObstacleRelative(k, {-0.8 - 0.45 * k, 0.0}, 0.0); }

Pose2D FusionRig::obstaclePose(int k) const { return sim_->robotPose(k + 1); }
void FusionRig::setObstaclePose(int k, const Pose2D& pose) { sim_->setRobotPose(k + 1, pose); }

void FusionRig::step() { sim_->runCycle(); }

std::array<SchemeFrame, 3> FusionRig::matchSchemes(const MatchLimits& limits) const {
  return {matchSonar(sonar(), truth(), limits),
          matchVision(Scheme::vc, color().obstacles, truth(), cameraRendered(), limits),
          matchVision(Scheme::vm, features().obstacles, truth(), cameraRendered(), limits)};
}

const GroundTruth& FusionRig::truth() const {
  return sim_->cognition(0)->blackboard().get<GroundTruth>();
}
const SonarObstaclePercept& FusionRig::sonar() const {
  return sim_->cognition(0)->blackboard().get<SonarObstaclePercept>();
}
const ColorObstaclePercept& FusionRig::color() const {
  return sim_->cognition(0)->blackboard().get<ColorObstaclePercept>();
}
const FeatureObstaclePercept& FusionRig::features() const {
  return sim_->cognition(0)->blackboard().get<FeatureObstaclePercept>();
}
const FrameInfo& FusionRig::frame() const {
  return sim_->cognition(0)->blackboard().get<FrameInfo>();
}
const OdometryData& FusionRig::odometry() const {
  return sim_->cognition(0)->blackboard().get<OdometryData>();
}

std::unique_ptr<ObstacleModel> FusionRig::makeObstacleModel(
    const SchemeErrorModels& models, const ObstacleModelParameters* override_params) {
  auto model = std::make_unique<ObstacleModel>();
  model->setName("ObstacleModel");
  if (override_params != nullptr) {
    model->setParameters(*override_params);
  } else {
    const ConfigPaths paths{config_root_, "", ""};
    if (const auto file = paths.find("ObstacleModel.yaml"))
      model->loadParameters(loadYamlFile(file->string()), file->string());
  }
  model->setErrorModels(models);
  Blackboard& bb = sim_->cognition(0)->blackboard();
  model->frame.bind(bb.get<FrameInfo>());
  model->odometry.bind(bb.get<OdometryData>());
  model->joints.bind(bb.get<JointAngles>());
  model->sonar.bind(bb.get<SonarObstaclePercept>());
  model->color.bind(bb.get<ColorObstaclePercept>());
  model->features.bind(bb.get<FeatureObstaclePercept>());
  return model;
}

PerceptChoice choosePercepts(const std::filesystem::path& config_root,
                             const std::string& requested) {
  PerceptChoice choice;
  if (requested.empty()) {
    std::vector<std::string> missing;
    for (const char* file : {"color_map.bin", "mser_sift_database.bin"})
      if (!std::filesystem::exists(config_root / "Learned" / file)) missing.emplace_back(file);
    if (missing.empty()) {
      choice.config_scenario = "fusion-real";
      return choice;
    }
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    choice.config_scenario = "fusion-oracle";
    choice.source = PerceptSource::oracle;
    choice.fallback_reason = "the real vision modules cannot run: Config/Learned/ lacks " + list +
                             " (run `cuefusion learn vision`); VC and VM come from PerceptOracle";
    return choice;
  }
  choice.config_scenario = requested;
  const auto file = config_root / "Scenarios" / requested / "modules.yaml";
  const YAML::Node node = loadYamlFile(file.string());
  const YAML::Node providers = node["providers"];
  auto provider = [&](const char* rep) {
    return providers && providers[rep] ? providers[rep].as<std::string>() : std::string();
  };
  if (provider("ColorObstaclePercept") == "PerceptOracle" &&
      provider("FeatureObstaclePercept") == "PerceptOracle") {
    choice.source = PerceptSource::oracle;
    choice.fallback_reason = "scenario '" + requested + "' takes VC and VM from PerceptOracle";
  }
  return choice;
}

Stat stat(const std::vector<double>& values) {
  Stat s;
  s.n = values.size();
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  for (double v : values) s.std += (v - s.mean) * (v - s.mean);
  s.std = values.size() > 1 ? std::sqrt(s.std / static_cast<double>(values.size() - 1)) : 0.0;
  return s;
}

}  // namespace cuefusion::app::fusion
