#pragma once
// Small scenes built in code for Sim2D tests: the SPL field without ball, cameras off, no
// sensor noise unless a test asks for it.

#include <string>

#include "Sim2D/Scenario/ScenarioConfig.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::sim2d::test {

inline ScenarioSettings quietScene(double duration_s = 5.0) {
  ScenarioSettings s;
  s.name = "test";
  s.duration_s = duration_s;
  s.ball.enabled = false;
  s.camera.enabled = false;
  s.sonar.noise_sigma_m = 0.0;
  s.sonar.dropout_probability = 0.0;
  s.sonar.false_echo_probability = 0.0;
  s.odometry = OdometryNoise{0.0, 0.0, 0.0, 0.0, 0.0};
  return s;
}

inline RobotSettings robotAt(int id, double x, double y, double rotation,
                             const std::string& controller = "stand") {
  RobotSettings r;
  r.id = id;
  r.name = "robot" + std::to_string(id);
  r.team = id % 2 == 0 ? "red" : "blue";
  r.pose = {x, y, rotation};
  r.controller.type = controller;
  return r;
}

inline RobotSettings goTo(int id, double x, double y, double rotation, double tx, double ty,
                          double speed_mps = 0.25) {
  RobotSettings r = robotAt(id, x, y, rotation, "go_to_target");
  r.controller.speed_mps = speed_mps;
  r.has_target = true;
  r.target = {tx, ty, 0.1};
  return r;
}

inline SimulatorOptions noCognition() {
  SimulatorOptions o;
  o.cognition = false;
  return o;
}

}  // namespace cuefusion::sim2d::test
