#pragma once
// The contents of a scenario.yaml file as plain structs. Each struct names its keys in
// visit(), so ParameterReader gives file/line/key errors for unknown keys and wrong types;
// ScenarioLoader adds the checks that need more than one key (required keys, enums, sizes).

#include <cstdint>
#include <string>
#include <vector>

#include "Sim2D/FieldDimensions.h"

namespace cuefusion::sim2d {

/// Walking engine limits (NAO-like defaults).
struct WalkLimits {
  double max_forward_mps = 0.25;
  double max_backward_mps = 0.15;
  double max_sideways_mps = 0.15;
  double max_turn_radps = 1.0;
  double max_forward_accel_mps2 = 0.5;  ///< also for braking and walking backwards
  double max_sideways_accel_mps2 = 0.5;
  double max_turn_accel_radps2 = 2.0;
  template <class V>
  void visit(V& v) {
    v("max_forward_mps", max_forward_mps);
    v("max_backward_mps", max_backward_mps);
    v("max_sideways_mps", max_sideways_mps);
    v("max_turn_radps", max_turn_radps);
    v("max_forward_accel_mps2", max_forward_accel_mps2);
    v("max_sideways_accel_mps2", max_sideways_accel_mps2);
    v("max_turn_accel_radps2", max_turn_accel_radps2);
  }
};

/// Odometry drift: systematic scale errors plus random noise relative to each step.
struct OdometryNoise {
  double translation_scale_error = 0.0;  ///< odometry reports (1 + this) x the true step
  double rotation_scale_error = 0.0;
  double translation_noise = 0.03;     ///< Gaussian sigma relative to the step length
  double rotation_noise = 0.03;        ///< Gaussian sigma relative to the step rotation
  double rotation_drift_radpm = 0.01;  ///< Gaussian sigma of extra rotation per metre walked
  template <class V>
  void visit(V& v) {
    v("translation_scale_error", translation_scale_error);
    v("rotation_scale_error", rotation_scale_error);
    v("translation_noise", translation_noise);
    v("rotation_noise", rotation_noise);
    v("rotation_drift_radpm", rotation_drift_radpm);
  }
};

/// The two chest sonars (ray fans through the world).
struct SonarSettings {
  double left_axis_rad = 0.4363;  ///< 25 deg left of forward
  double right_axis_rad = -0.4363;
  double cone_width_rad = 1.0472;  ///< 60 deg
  int rays_per_cone = 9;
  double mount_forward_m = 0.05;  ///< sensors sit this far in front of the body centre
  double min_range_m = 0.2;       ///< nearer echoes read as min_range_m
  double max_range_m = 1.5;       ///< beyond: no echo (reads no_echo_reading_m)
  /// What a sensor reads when nothing echoes within max_range_m: a NAO reports no echo as its
  /// maximum reading, not as an error (NaN is reserved for dropouts).
  double no_echo_reading_m = 5.0;
  double noise_sigma_m = 0.02;
  double dropout_probability = 0.02;     ///< reading is NaN
  double false_echo_probability = 0.01;  ///< reading is a random short range
  double false_echo_max_m = 0.8;
  template <class V>
  void visit(V& v) {
    v("left_axis_rad", left_axis_rad);
    v("right_axis_rad", right_axis_rad);
    v("cone_width_rad", cone_width_rad);
    v("rays_per_cone", rays_per_cone);
    v("mount_forward_m", mount_forward_m);
    v("min_range_m", min_range_m);
    v("max_range_m", max_range_m);
    v("no_echo_reading_m", no_echo_reading_m);
    v("noise_sigma_m", noise_sigma_m);
    v("dropout_probability", dropout_probability);
    v("false_echo_probability", false_echo_probability);
    v("false_echo_max_m", false_echo_max_m);
  }
};

/// Head joints: limits and speed (yaw left-positive, pitch down-positive).
struct HeadLimits {
  double min_yaw_rad = -2.0857;  ///< -119.5 deg
  double max_yaw_rad = 2.0857;
  double min_pitch_rad = -0.6720;  ///< -38.5 deg (up)
  double max_pitch_rad = 0.5149;   ///< +29.5 deg (down)
  double max_speed_radps = 5.0;
  template <class V>
  void visit(V& v) {
    v("min_yaw_rad", min_yaw_rad);
    v("max_yaw_rad", max_yaw_rad);
    v("min_pitch_rad", min_pitch_rad);
    v("max_pitch_rad", max_pitch_rad);
    v("max_speed_radps", max_speed_radps);
  }
};

/// Camera on/off and resolution.
struct CameraSettings {
  bool enabled = true;
  int width_px = 640;
  int height_px = 480;
  double diagonal_fov_rad = 1.0123;  ///< 58 deg
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("width_px", width_px);
    v("height_px", height_px);
    v("diagonal_fov_rad", diagonal_fov_rad);
  }
};

/// A lighting change that takes effect at time_s.
struct LightingChange {
  double time_s = 0.0;
  double gain = 1.0;
  std::vector<double> color_cast{1.0, 1.0, 1.0};  ///< B, G, R factors
  double noise_sigma = 3.0;
  template <class V>
  void visit(V& v) {
    v("time_s", time_s);
    v("gain", gain);
    v("color_cast", color_cast);
    v("noise_sigma", noise_sigma);
  }
};

/// Scene lighting and camera sensor noise, with changes over time.
struct LightingSettings {
  double gain = 1.0;
  std::vector<double> color_cast{1.0, 1.0, 1.0};  ///< B, G, R factors
  double noise_sigma = 3.0;                       ///< grey levels
  std::vector<LightingChange> changes;
  template <class V>
  void visit(V& v) {
    v("gain", gain);
    v("color_cast", color_cast);
    v("noise_sigma", noise_sigma);
    v("changes", changes);
  }
};

/// Where the scene is: the field (or a room-sized carpet) and its surroundings.
struct LocationSettings {
  FieldDimensions field;
  bool goals = true;         ///< goal posts and nets
  int background_style = 0;  ///< 0: sports hall, 1: office
  template <class V>
  void visit(V& v) {
    v("field", field);
    v("goals", goals);
    v("background_style", background_style);
  }
};

/// The ball.
struct BallSettings {
  bool enabled = true;
  std::vector<double> position_m{0.0, 0.0};
  std::vector<double> velocity_mps{0.0, 0.0};
  double radius_m = 0.05;
  double linear_damping = 0.8;  ///< rolling resistance of the carpet
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("position_m", position_m);
    v("velocity_mps", velocity_mps);
    v("radius_m", radius_m);
    v("linear_damping", linear_damping);
  }
};

/// A scripted displacement: at time_s walk to (or, teleport, be placed at) the pose.
struct ScriptStep {
  double time_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double rotation_rad = 0.0;
  bool teleport = false;
  template <class V>
  void visit(V& v) {
    v("time_s", time_s);
    v("x_m", x_m);
    v("y_m", y_m);
    v("rotation_rad", rotation_rad);
    v("teleport", teleport);
  }
};

/// A robot's built-in motion controller and its parameters (keys used by its type).
struct ControllerSettings {
  std::string type = "stand";  ///< stand, random_walk, waypoints, scripted, go_to_target, cognition
  double speed_mps = 0.2;      ///< waypoints, scripted, go_to_target
  std::vector<double> speed_range_mps{0.05, 0.2};          ///< random_walk
  std::vector<double> turn_rate_range_radps{-0.6, 0.6};    ///< random_walk
  std::vector<double> segment_duration_range_s{1.0, 4.0};  ///< random_walk
  double border_margin_m = 0.6;  ///< random_walk turns back this far inside the carpet
  std::vector<std::vector<double>> waypoints;  ///< [x, y] each
  bool loop = true;
  std::vector<ScriptStep> script;
  double arrival_tolerance_m = 0.1;
  template <class V>
  void visit(V& v) {
    v("type", type);
    v("speed_mps", speed_mps);
    v("speed_range_mps", speed_range_mps);
    v("turn_rate_range_radps", turn_rate_range_radps);
    v("segment_duration_range_s", segment_duration_range_s);
    v("border_margin_m", border_margin_m);
    v("waypoints", waypoints);
    v("loop", loop);
    v("script", script);
    v("arrival_tolerance_m", arrival_tolerance_m);
  }
};

/// A target zone (centre and radius, field frame).
struct TargetZone {
  double x_m = 0.0;
  double y_m = 0.0;
  double radius_m = 0.3;
  template <class V>
  void visit(V& v) {
    v("x_m", x_m);
    v("y_m", y_m);
    v("radius_m", radius_m);
  }
};

/// One robot of the scenario.
struct RobotSettings {
  int id = 0;
  std::string name;          ///< config name (Config/Robots/<name>); default robot<id>
  std::string team = "red";  ///< red or blue
  std::vector<double> pose{0.0, 0.0, 0.0};  ///< x_m, y_m, rotation_rad (field frame)
  ControllerSettings controller;
  bool has_target = false;  ///< set by the loader when `target` is given
  TargetZone target;
  bool cognition = false;     ///< run a cognition instance (always for controller cognition)
  double head_yaw_rad = 0.0;  ///< head angles of built-in controllers
  double head_pitch_rad = 0.35;
  template <class V>
  void visit(V& v) {
    v("id", id);
    v("name", name);
    v("team", team);
    v("pose", pose);
    v("controller", controller);
    v("target", target);
    v("cognition", cognition);
    v("head_yaw_rad", head_yaw_rad);
    v("head_pitch_rad", head_pitch_rad);
  }
};

/// A static box obstacle (desk, cabinet, box).
struct ObstacleSettings {
  int id = -1;  ///< default 100 + index
  std::vector<double> pose{0.0, 0.0, 0.0};
  std::vector<double> size_m{0.8, 0.6};
  double height_m = 0.75;
  std::vector<int> color_bgr{90, 110, 140};
  template <class V>
  void visit(V& v) {
    v("id", id);
    v("pose", pose);
    v("size_m", size_m);
    v("height_m", height_m);
    v("color_bgr", color_bgr);
  }
};

/// A success or failure predicate; the run passes when all hold.
struct PredicateSettings {
  std::string type;  ///< reach_target, no_collision, min_clearance
  int robot = 0;
  double by_s = -1.0;     ///< reach_target: deadline (default: the duration)
  bool has_zone = false;  ///< set by the loader when `zone` is given
  TargetZone zone;        ///< reach_target: default the robot's target
  double min_m = 0.0;     ///< min_clearance
  template <class V>
  void visit(V& v) {
    v("type", type);
    v("robot", robot);
    v("by_s", by_s);
    v("zone", zone);
    v("min_m", min_m);
  }
};

/// A whole scenario file.
struct ScenarioSettings {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  double duration_s = 30.0;
  LocationSettings location;
  BallSettings ball;
  WalkLimits walk;
  OdometryNoise odometry;
  SonarSettings sonar;
  HeadLimits head;
  CameraSettings camera;
  LightingSettings lighting;
  std::vector<RobotSettings> robots;
  std::vector<ObstacleSettings> obstacles;
  std::vector<PredicateSettings> predicates;
  template <class V>
  void visit(V& v) {
    v("name", name);
    v("description", description);
    v("seed", seed);
    v("duration_s", duration_s);
    v("location", location);
    v("ball", ball);
    v("walk", walk);
    v("odometry", odometry);
    v("sonar", sonar);
    v("head", head);
    v("camera", camera);
    v("lighting", lighting);
    v("robots", robots);
    v("obstacles", obstacles);
    v("predicates", predicates);
  }
};

}  // namespace cuefusion::sim2d
