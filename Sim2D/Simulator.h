#pragma once
// Sim2D's top level: a scenario's world, its robots (built-in controllers or their own
// cognition instances), the sensor boundary between them, and the run's records.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Framework/Cognition.h"
#include "Representations/Infrastructure/SonarData.h"
#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/Camera/RenderScene.h"
#include "Sim2D/Robot/RemoteCognition.h"
#include "Sim2D/Scenario/Predicates.h"
#include "Sim2D/Scenario/ScenarioConfig.h"
#include "Sim2D/SimRecord.h"
#include "Sim2D/World/PhysicsWorld.h"

namespace cuefusion::sim2d {

/// How to run a scenario (overrides of the file and where cognitions find their config).
struct SimulatorOptions {
  std::filesystem::path config_root;  ///< Config/ (empty: defaultConfigRoot())
  std::string config_scenario;        ///< ConfigPaths::scenario of the robots' cognitions
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::optional<bool> camera;  ///< overrides camera.enabled
  bool cognition = true;       ///< false: no cognition instances (their robots stand still)
  /// For each robot that runs a cognition: its cognition in another process, or nullptr (the
  /// default) for one in this process. Remote cognitions are not shown to a CognitionObserver.
  std::function<std::unique_ptr<RemoteCognition>(int robot_id)> remote_cognition;
};

class RobotSim;
class CameraRenderer;

/// Sees each robot's cognition at the sensor boundary every cycle (a cycle log, say).
class CognitionObserver {
 public:
  virtual ~CognitionObserver() = default;
  /// The cycle's inputs are on the blackboard; the cognition has not run yet.
  virtual void inputsReady(int robot_id, Cognition& cognition) = 0;
  /// The cognition ran; its outputs (WalkRequest, HeadRequest) are on the blackboard.
  virtual void cycleRan(int robot_id, Cognition& cognition) = 0;
};

/// A running scenario. Deterministic: the same settings and options give the same run.
class Simulator {
 public:
  static constexpr int kStepsPerCycle = 2;  ///< 60 Hz physics, 30 Hz cognition
  static constexpr double kCycle_s = PhysicsWorld::kStep_s * kStepsPerCycle;

  Simulator(ScenarioSettings scenario, SimulatorOptions options);
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;
  ~Simulator();

  /// One cognition cycle: sense (sensor boundary), think (controllers and cognitions), act
  /// (two physics steps of the walk model), record.
  void runCycle();
  /// Cycles until the duration is reached; `after_cycle` is called after each.
  void run(const std::function<void(const Simulator&)>& after_cycle = {});
  [[nodiscard]] bool finished() const;

  [[nodiscard]] const ScenarioSettings& scenario() const { return scenario_; }
  [[nodiscard]] double time_s() const;
  [[nodiscard]] std::int64_t cycle() const { return cycle_; }
  [[nodiscard]] bool cameraEnabled() const { return camera_enabled_; }
  [[nodiscard]] const PhysicsWorld& world() const { return *world_; }

  [[nodiscard]] std::vector<int> robotIds() const;
  [[nodiscard]] Pose2D robotPose(int id) const;
  /// Places a robot (by hand: velocity zero, not counted as walking or odometry).
  void setRobotPose(int id, const Pose2D& pose);
  /// Sets the head joints at once (within limits).
  void setHeadAngles(int id, double yaw_rad, double pitch_rad);
  [[nodiscard]] double headYaw(int id) const;
  [[nodiscard]] double headPitch(int id) const;
  /// The robot's cognition instance in this process, or nullptr.
  [[nodiscard]] Cognition* cognition(int id) const;
  /// From the next cycle on, `observer` (not owned; nullptr: none) sees every cognition's cycle.
  void observeCognitions(CognitionObserver* observer) { observer_ = observer; }
  [[nodiscard]] Pose2D odometry(int id) const;
  /// The last sonar readings of a robot with a cognition (measured each cycle).
  [[nodiscard]] SonarData lastSonar(int id) const;
  /// Sonar readings for the robot's current pose, measured now (uses its sonar noise stream).
  SonarData measureSonar(int id);

  /// Truth for one robot now (obstacles in its frame; no image boxes).
  [[nodiscard]] GroundTruth groundTruth(int id) const;
  /// The world as the renderer sees it now.
  [[nodiscard]] RenderScene renderScene() const;
  /// The camera of a robot now.
  [[nodiscard]] CameraView cameraView(int id) const;
  /// Renders robot `id`'s camera now (also when cameras are off for the run); ground truth
  /// visibility in frame.visible.
  RenderedFrame renderCamera(int id, bool with_masks = false);
  /// Asks the next cycle to render this robot's camera at sense time (kept as lastFrame).
  void requestFrame(int id);
  /// The frame rendered for `id` in the last cycle, if any, with the ground truth of that
  /// instant (image boxes merged in).
  [[nodiscard]] const RenderedFrame* lastFrame(int id) const;
  [[nodiscard]] const GroundTruth* lastFrameTruth(int id) const;

  [[nodiscard]] const std::vector<RobotRecord>& records() const { return records_; }
  [[nodiscard]] std::vector<PredicateResult> evaluatePredicates() const;
  /// All predicates hold.
  [[nodiscard]] bool passed() const;

 private:
  RobotSim& robot(int id) const;
  RenderedFrame renderWith(const RenderScene& scene, int id, bool with_masks);
  void sense();
  void think();
  void act();
  void updateClearance();
  [[nodiscard]] Lighting lightingAt(double time_s) const;

  ScenarioSettings scenario_;
  SimulatorOptions options_;
  bool camera_enabled_ = false;
  std::unique_ptr<PhysicsWorld> world_;
  std::vector<std::unique_ptr<RobotSim>> robots_;
  std::vector<RobotRecord> records_;
  std::unique_ptr<CameraRenderer> renderer_;
  std::vector<int> frame_requests_;
  CognitionObserver* observer_ = nullptr;
  std::int64_t cycle_ = 0;
  std::int64_t steps_ = 0;
  std::size_t contacts_seen_ = 0;
};

}  // namespace cuefusion::sim2d
