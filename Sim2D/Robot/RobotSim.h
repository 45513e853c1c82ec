#pragma once
#include <memory>
#include <optional>

#include "Framework/Cognition.h"
#include "Framework/Math/Pose2DMath.h"
#include "Representations/Infrastructure/SonarData.h"
#include "Representations/Motion/HeadRequest.h"
#include "Representations/Motion/WalkRequest.h"
#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/Camera/RenderScene.h"
#include "Sim2D/Control/MotionController.h"
#include "Sim2D/Rng.h"
#include "Sim2D/Robot/HeadModel.h"
#include "Sim2D/Robot/OdometrySimulator.h"
#include "Sim2D/Robot/RemoteCognition.h"
#include "Sim2D/Robot/WalkModel.h"
#include "Sim2D/Sensors/SonarSimulator.h"

namespace cuefusion::sim2d {

/// One simulated robot: its body, walk, head, sensors and what drives it.
class RobotSim {
 public:
  RobotSim(const RobotSettings& settings, const ScenarioSettings& scenario, b2Body* body)
      : settings(settings),
        body(body),
        walk(scenario.walk),
        head(scenario.head),
        odometry(scenario.odometry, makeRng(scenario.seed, settings.id, RngPurpose::odometry)),
        sonar(scenario.sonar, makeRng(scenario.seed, settings.id, RngPurpose::sonar)),
        controller(makeController(settings, scenario.walk,
                                  makeRng(scenario.seed, settings.id, RngPurpose::controller))) {
    head.set(settings.head_yaw_rad, settings.head_pitch_rad);
    head_request.yaw_rad = settings.head_yaw_rad;
    head_request.pitch_rad = settings.head_pitch_rad;
  }

  /// The boundary blackboard of whatever cognition drives the robot (local or remote), or nullptr.
  [[nodiscard]] Blackboard* brain() const {
    if (cognition) return &cognition->blackboard();
    return remote ? &remote->blackboard() : nullptr;
  }

  /// The body's true pose (field frame).
  [[nodiscard]] Pose2D pose() const {
    const b2Vec2 p = body->GetPosition();
    return {{p.x, p.y}, normalizeAngle(body->GetAngle())};
  }

  RobotSettings settings;
  b2Body* body;
  WalkModel walk;
  HeadModel head;
  OdometrySimulator odometry;
  SonarSimulator sonar;
  std::unique_ptr<MotionController> controller;  ///< nullptr: driven by its cognition
  std::unique_ptr<Cognition> cognition;
  std::unique_ptr<RemoteCognition> remote;  ///< instead of `cognition`: one in another process
  WalkRequest walk_request;
  HeadRequest head_request;
  SonarData last_sonar;
  std::optional<RenderedFrame> frame;      ///< rendered this cycle
  std::optional<GroundTruth> frame_truth;  ///< truth at the frame's instant
  bool render_this_cycle = false;
};

}  // namespace cuefusion::sim2d
