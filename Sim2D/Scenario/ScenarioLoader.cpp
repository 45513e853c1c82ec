#include "Sim2D/Scenario/ScenarioLoader.h"

#include <algorithm>
#include <set>

#include "Framework/Error.h"
#include "Framework/Parameters.h"

namespace cuefusion::sim2d {

namespace {

const std::set<std::string, std::less<>> kControllerTypes{"stand",    "random_walk",  "waypoints",
                                                          "scripted", "go_to_target", "cognition"};
const std::set<std::string, std::less<>> kPredicateTypes{"reach_target", "no_collision",
                                                         "min_clearance"};

/// Raises ConfigErrors located at a key of a YAML mapping.
class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& map, const std::string& key, const std::string& path,
                         const std::string& what) const {
    const YAML::Node child = map.IsMap() ? map[key] : YAML::Node();
    const int line = (child ? child.Mark().line : map.Mark().line) + 1;
    throw ConfigError(file_, line, path, what);
  }
  void require(const YAML::Node& map, const std::string& key, const std::string& path) const {
    if (!map.IsMap() || !map[key]) fail(map, key, path, "missing required key");
  }
  template <class T>
  void size(const YAML::Node& map, const std::string& key, const std::string& path,
            const std::vector<T>& value, std::size_t n) const {
    if (value.size() != n)
      fail(map, key, path,
           "expected a list of " + std::to_string(n) + " values, got " +
               std::to_string(value.size()));
  }
  void range(const YAML::Node& map, const std::string& key, const std::string& path,
             const std::vector<double>& value) const {
    size(map, key, path, value, 2);
    if (value[0] > value[1]) fail(map, key, path, "expected [min, max] with min <= max");
  }
  void probability(const YAML::Node& map, const std::string& key, const std::string& path,
                   double p) const {
    if (!(p >= 0.0 && p <= 1.0)) fail(map, key, path, "expected a probability in [0, 1]");
  }
  void positive(const YAML::Node& map, const std::string& key, const std::string& path,
                double v) const {
    if (!(v > 0.0)) fail(map, key, path, "expected a positive value");
  }

 private:
  std::string file_;
};

YAML::Node child(const YAML::Node& map, const std::string& key) {
  return map.IsMap() && map[key] ? map[key] : YAML::Node(YAML::NodeType::Map);
}

void checkCastList(const Checker& c, const YAML::Node& map, const std::string& path,
                   const std::vector<double>& cast) {
  c.size(map, "color_cast", path + "color_cast", cast, 3);
  for (double f : cast)
    if (!(f >= 0.0)) c.fail(map, "color_cast", path + "color_cast", "factors must be >= 0");
}

void checkRobots(const Checker& c, const YAML::Node& root, ScenarioSettings& s) {
  const YAML::Node robots = root["robots"];
  if (!robots.IsSequence() || robots.size() == 0)
    c.fail(root, "robots", "robots", "expected a non-empty list of robots");
  std::set<int> ids;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    RobotSettings& r = s.robots[i];
    const YAML::Node node = robots[i];
    const std::string path = "robots[" + std::to_string(i) + "].";
    c.require(node, "id", path + "id");
    c.require(node, "pose", path + "pose");
    if (r.id < 0) c.fail(node, "id", path + "id", "robot ids must be >= 0");
    if (!ids.insert(r.id).second)
      c.fail(node, "id", path + "id", "duplicate robot id " + std::to_string(r.id));
    if (r.name.empty()) r.name = "robot" + std::to_string(r.id);
    if (r.team != "red" && r.team != "blue")
      c.fail(node, "team", path + "team", "expected red or blue, got '" + r.team + "'");
    c.size(node, "pose", path + "pose", r.pose, 3);
    r.has_target = node["target"].IsDefined();
    if (r.has_target)
      c.positive(child(node, "target"), "radius_m", path + "target.radius_m", r.target.radius_m);
    const YAML::Node ctrl = child(node, "controller");
    const std::string cpath = path + "controller.";
    auto& k = r.controller;
    if (!kControllerTypes.contains(k.type))
      c.fail(ctrl, "type", cpath + "type",
             "unknown controller '" + k.type +
                 "' (stand, random_walk, waypoints, scripted, go_to_target, cognition)");
    c.range(ctrl, "speed_range_mps", cpath + "speed_range_mps", k.speed_range_mps);
    c.range(ctrl, "turn_rate_range_radps", cpath + "turn_rate_range_radps",
            k.turn_rate_range_radps);
    c.range(ctrl, "segment_duration_range_s", cpath + "segment_duration_range_s",
            k.segment_duration_range_s);
    c.positive(ctrl, "segment_duration_range_s", cpath + "segment_duration_range_s",
               k.segment_duration_range_s[0]);
    for (const auto& w : k.waypoints) c.size(ctrl, "waypoints", cpath + "waypoints", w, 2);
    if (k.type == "waypoints" && k.waypoints.empty())
      c.fail(ctrl, "waypoints", cpath + "waypoints", "controller waypoints needs waypoints");
    if (k.type == "scripted" && k.script.empty())
      c.fail(ctrl, "script", cpath + "script", "controller scripted needs a script");
    for (std::size_t j = 1; j < k.script.size(); ++j)
      if (k.script[j].time_s < k.script[j - 1].time_s)
        c.fail(ctrl, "script", cpath + "script", "script steps must be in time order");
    if (k.type == "go_to_target" && !r.has_target)
      c.fail(node, "controller", path + "target", "controller go_to_target needs a target");
    c.positive(ctrl, "arrival_tolerance_m", cpath + "arrival_tolerance_m", k.arrival_tolerance_m);
    if (k.type == "cognition") r.cognition = true;
  }
}

void checkObstacles(const Checker& c, const YAML::Node& root, ScenarioSettings& s) {
  std::set<int> ids;
  for (const auto& r : s.robots) ids.insert(r.id);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    auto& o = s.obstacles[i];
    const YAML::Node node = root["obstacles"][i];
    const std::string path = "obstacles[" + std::to_string(i) + "].";
    c.require(node, "pose", path + "pose");
    c.require(node, "size_m", path + "size_m");
    if (o.id < 0) o.id = 100 + static_cast<int>(i);
    if (!ids.insert(o.id).second)
      c.fail(node, "id", path + "id", "id " + std::to_string(o.id) + " is already used");
    c.size(node, "pose", path + "pose", o.pose, 3);
    c.size(node, "size_m", path + "size_m", o.size_m, 2);
    c.positive(node, "size_m", path + "size_m", std::min(o.size_m[0], o.size_m[1]));
    c.positive(node, "height_m", path + "height_m", o.height_m);
    c.size(node, "color_bgr", path + "color_bgr", o.color_bgr, 3);
    for (int v : o.color_bgr)
      if (v < 0 || v > 255) c.fail(node, "color_bgr", path + "color_bgr", "expected 0..255");
  }
}

void checkPredicates(const Checker& c, const YAML::Node& root, ScenarioSettings& s) {
  for (std::size_t i = 0; i < s.predicates.size(); ++i) {
    auto& p = s.predicates[i];
    const YAML::Node node = root["predicates"][i];
    const std::string path = "predicates[" + std::to_string(i) + "].";
    c.require(node, "type", path + "type");
    c.require(node, "robot", path + "robot");
    if (!kPredicateTypes.contains(p.type))
      c.fail(node, "type", path + "type",
             "unknown predicate '" + p.type + "' (reach_target, no_collision, min_clearance)");
    auto robot = std::find_if(s.robots.begin(), s.robots.end(),
                              [&](const RobotSettings& r) { return r.id == p.robot; });
    if (robot == s.robots.end())
      c.fail(node, "robot", path + "robot", "no robot with id " + std::to_string(p.robot));
    p.has_zone = node["zone"].IsDefined();
    if (p.type == "reach_target" && !p.has_zone && !robot->has_target)
      c.fail(node, "type", path + "zone", "reach_target needs a zone or a robot with a target");
    if (p.by_s < 0.0) p.by_s = s.duration_s;
    if (p.type == "min_clearance") c.require(node, "min_m", path + "min_m");
  }
}

void checkSensors(const Checker& c, const YAML::Node& root, const ScenarioSettings& s) {
  const YAML::Node sonar = child(root, "sonar");
  c.positive(sonar, "rays_per_cone", "sonar.rays_per_cone", s.sonar.rays_per_cone);
  c.positive(sonar, "min_range_m", "sonar.min_range_m", s.sonar.min_range_m);
  if (s.sonar.max_range_m <= s.sonar.min_range_m)
    c.fail(sonar, "max_range_m", "sonar.max_range_m", "must exceed min_range_m");
  if (!(s.sonar.no_echo_reading_m > s.sonar.max_range_m))
    c.fail(sonar, "no_echo_reading_m", "sonar.no_echo_reading_m",
           "must exceed max_range_m (no echo must not read as an obstacle)");
  c.probability(sonar, "dropout_probability", "sonar.dropout_probability",
                s.sonar.dropout_probability);
  c.probability(sonar, "false_echo_probability", "sonar.false_echo_probability",
                s.sonar.false_echo_probability);
  const YAML::Node camera = child(root, "camera");
  c.positive(camera, "width_px", "camera.width_px", s.camera.width_px);
  c.positive(camera, "height_px", "camera.height_px", s.camera.height_px);
  const YAML::Node lighting = child(root, "lighting");
  checkCastList(c, lighting, "lighting.", s.lighting.color_cast);
  for (std::size_t i = 0; i < s.lighting.changes.size(); ++i)
    checkCastList(c, lighting["changes"][i], "lighting.changes[" + std::to_string(i) + "].",
                  s.lighting.changes[i].color_cast);
  const YAML::Node ball = child(root, "ball");
  c.size(ball, "position_m", "ball.position_m", s.ball.position_m, 2);
  c.size(ball, "velocity_mps", "ball.velocity_mps", s.ball.velocity_mps, 2);
  const YAML::Node walk = child(root, "walk");
  c.positive(walk, "max_forward_accel_mps2", "walk.max_forward_accel_mps2",
             s.walk.max_forward_accel_mps2);
  c.positive(walk, "max_sideways_accel_mps2", "walk.max_sideways_accel_mps2",
             s.walk.max_sideways_accel_mps2);
  c.positive(walk, "max_turn_accel_radps2", "walk.max_turn_accel_radps2",
             s.walk.max_turn_accel_radps2);
}

}  // namespace

ScenarioLocation resolveScenario(const std::filesystem::path& config_root,
                                 const std::string& name_or_path) {
  namespace fs = std::filesystem;
  const fs::path given(name_or_path);
  fs::path dir;
  fs::path file;
  if (fs::is_regular_file(given)) {
    file = given;
    dir = fs::absolute(given).parent_path();
  } else if (fs::is_directory(given) && given.has_parent_path()) {
    dir = fs::absolute(given);
    file = dir / "scenario.yaml";
  } else {
    dir = config_root / "Scenarios" / name_or_path;
    file = dir / "scenario.yaml";
  }
  if (!fs::is_regular_file(file))
    throw ConfigError(file.string(), 0, "",
                      "no scenario file (looked for '" + name_or_path +
                          "' as a scenario name, directory or file)");
  ScenarioLocation location{file, {}};
  const fs::path scenarios = fs::weakly_canonical(config_root / "Scenarios");
  const fs::path canonical = fs::weakly_canonical(dir);
  // Inside Config/Scenarios the cognitions search that scenario by name; elsewhere by its
  // absolute directory (ConfigPaths joins it onto root/Scenarios, which keeps an absolute path).
  location.config_scenario =
      canonical.parent_path() == scenarios ? canonical.filename().string() : canonical.string();
  return location;
}

ScenarioSettings loadScenarioFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YAML::Node root = loadYamlFile(file);
  if (!root.IsMap()) throw ConfigError(file, root.Mark().line + 1, "", "expected a mapping");
  ScenarioSettings s;
  ParameterReader::read(root, file, s);
  const Checker c(file);
  c.require(root, "duration_s", "duration_s");
  c.require(root, "robots", "robots");
  c.positive(root, "duration_s", "duration_s", s.duration_s);
  if (s.name.empty()) s.name = path.parent_path().filename().string();
  checkRobots(c, root, s);
  checkObstacles(c, root, s);
  checkPredicates(c, root, s);
  checkSensors(c, root, s);
  return s;
}

void validateScenarioDirectory(const ConfigPaths& paths) {
  const auto file = paths.scenarioDir() / "scenario.yaml";
  if (std::filesystem::exists(file)) (void)loadScenarioFile(file);
}

}  // namespace cuefusion::sim2d
