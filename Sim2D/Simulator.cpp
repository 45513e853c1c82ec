#include "Sim2D/Simulator.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "Framework/Error.h"
#include "Framework/Math/Pose2DMath.h"
#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Infrastructure/OdometryData.h"
#include "Sim2D/Camera/CameraRenderer.h"
#include "Sim2D/Robot/RobotSim.h"
#include "Sim2D/World/Clearance.h"

namespace cuefusion::sim2d {

Simulator::Simulator(ScenarioSettings scenario, SimulatorOptions options)
    : scenario_(std::move(scenario)), options_(std::move(options)) {
  if (options_.seed) scenario_.seed = *options_.seed;
  if (options_.duration_s) scenario_.duration_s = *options_.duration_s;
  if (options_.camera) scenario_.camera.enabled = *options_.camera;
  if (options_.config_root.empty()) options_.config_root = defaultConfigRoot();
  camera_enabled_ = scenario_.camera.enabled;
  world_ = std::make_unique<PhysicsWorld>(scenario_);
  std::map<std::string, int> team_players;
  for (const auto& settings : scenario_.robots) {
    const Pose2D pose{{settings.pose[0], settings.pose[1]}, settings.pose[2]};
    auto robot =
        std::make_unique<RobotSim>(settings, scenario_, world_->addRobot(settings.id, pose));
    if (options_.cognition && settings.cognition) {
      if (options_.remote_cognition) robot->remote = options_.remote_cognition(settings.id);
      if (!robot->remote)
        robot->cognition = std::make_unique<Cognition>(
            ConfigPaths{options_.config_root, options_.config_scenario, settings.name},
            settings.id);
      GameState& game = robot->brain()->get<GameState>();
      game.team_number = settings.team == "red" ? 1 : 2;
      game.player_number = ++team_players[settings.team];
    }
    RobotRecord record;
    record.id = settings.id;
    record.team = settings.team;
    record.trajectory.push_back({0.0, pose});
    records_.push_back(std::move(record));
    robots_.push_back(std::move(robot));
  }
  if (camera_enabled_) renderer_ = std::make_unique<CameraRenderer>(renderScene());
}

Simulator::~Simulator() = default;

double Simulator::time_s() const { return static_cast<double>(steps_) * PhysicsWorld::kStep_s; }

bool Simulator::finished() const { return time_s() >= scenario_.duration_s - 1e-9; }

RobotSim& Simulator::robot(int id) const {
  for (const auto& r : robots_)
    if (r->settings.id == id) return *r;
  throw Error("Sim2D: no robot with id " + std::to_string(id));
}

std::vector<int> Simulator::robotIds() const {
  std::vector<int> ids;
  for (const auto& r : robots_) ids.push_back(r->settings.id);
  return ids;
}

Pose2D Simulator::robotPose(int id) const { return robot(id).pose(); }

void Simulator::setRobotPose(int id, const Pose2D& pose) {
  RobotSim& r = robot(id);
  r.body->SetTransform(b2Vec2(static_cast<float>(pose.translation_m.x()),
                              static_cast<float>(pose.translation_m.y())),
                       static_cast<float>(pose.rotation_rad));
  r.body->SetLinearVelocity(b2Vec2(0.0F, 0.0F));
  r.body->SetAngularVelocity(0.0F);
  r.walk.reset();
}

void Simulator::setHeadAngles(int id, double yaw_rad, double pitch_rad) {
  RobotSim& r = robot(id);
  r.head.set(yaw_rad, pitch_rad);
  r.head_request.yaw_rad = r.head.yaw_rad();
  r.head_request.pitch_rad = r.head.pitch_rad();
}

double Simulator::headYaw(int id) const { return robot(id).head.yaw_rad(); }
double Simulator::headPitch(int id) const { return robot(id).head.pitch_rad(); }
Cognition* Simulator::cognition(int id) const { return robot(id).cognition.get(); }
Pose2D Simulator::odometry(int id) const { return robot(id).odometry.pose(); }
SonarData Simulator::lastSonar(int id) const { return robot(id).last_sonar; }

SonarData Simulator::measureSonar(int id) {
  RobotSim& r = robot(id);
  return r.sonar.measure(*world_, id, r.pose());
}

GroundTruth Simulator::groundTruth(int id) const {
  const RobotSim& self = robot(id);
  GroundTruth truth;
  truth.valid = true;
  truth.robot_pose = self.pose();
  const Eigen::Rotation2Dd to_robot(-truth.robot_pose.rotation_rad);
  auto add = [&](int obstacle_id, bool is_robot, const Eigen::Vector2d& position_field,
                 const Eigen::Vector2d& velocity_field, double radius_m) {
    GroundTruthObstacle o;
    o.id = obstacle_id;
    o.is_robot = is_robot;
    o.position_m = inverseTransformPoint(truth.robot_pose, position_field);
    o.velocity_mps = to_robot * velocity_field;
    o.radius_m = radius_m;
    o.distance_m = o.position_m.norm();
    o.bearing_rad = std::atan2(o.position_m.y(), o.position_m.x());
    truth.obstacles.push_back(o);
  };
  for (const auto& other : robots_) {
    if (other->settings.id == id) continue;
    const b2Vec2 v = other->body->GetLinearVelocity();
    add(other->settings.id, true, other->pose().translation_m, {v.x, v.y},
        PhysicsWorld::kRobotRadius_m);
  }
  for (const auto& box : world_->boxes())
    add(box.id, false, {box.pose[0], box.pose[1]}, Eigen::Vector2d::Zero(),
        0.5 * std::hypot(box.size_m[0], box.size_m[1]));
  return truth;
}

Lighting Simulator::lightingAt(double time_s) const {
  const auto& l = scenario_.lighting;
  Lighting lighting{l.gain, {l.color_cast[0], l.color_cast[1], l.color_cast[2]}, l.noise_sigma};
  for (const auto& change : l.changes) {
    if (change.time_s > time_s) break;
    lighting = {change.gain,
                {change.color_cast[0], change.color_cast[1], change.color_cast[2]},
                change.noise_sigma};
  }
  return lighting;
}

RenderScene Simulator::renderScene() const {
  RenderScene scene;
  scene.field = scenario_.location.field;
  for (const auto& r : robots_)
    scene.robots.push_back({r->settings.id, r->pose(),
                            r->settings.team == "red" ? TeamColor::red : TeamColor::blue, 0.58});
  for (const auto& box : world_->boxes()) {
    RenderBox b;
    b.id = box.id;
    b.pose = {{box.pose[0], box.pose[1]}, box.pose[2]};
    b.size_m = {box.size_m[0], box.size_m[1]};
    b.height_m = box.height_m;
    b.color_bgr = cv::Vec3b(static_cast<std::uint8_t>(box.color_bgr[0]),
                            static_cast<std::uint8_t>(box.color_bgr[1]),
                            static_cast<std::uint8_t>(box.color_bgr[2]));
    scene.boxes.push_back(b);
  }
  if (const b2Body* ball = world_->ball()) {
    scene.ball =
        RenderBall{{ball->GetPosition().x, ball->GetPosition().y}, scenario_.ball.radius_m};
  }
  scene.lighting = lightingAt(time_s());
  scene.background_style = scenario_.location.background_style;
  scene.background_seed = scenario_.seed;
  return scene;
}

CameraView Simulator::cameraView(int id) const {
  const RobotSim& r = robot(id);
  CameraView view;
  view.robot_id = id;
  view.robot_pose = r.pose();
  view.head_yaw_rad = r.head.yaw_rad();
  view.head_pitch_rad = r.head.pitch_rad();
  view.info = makeCameraInfo(scenario_.camera.width_px, scenario_.camera.height_px,
                             scenario_.camera.diagonal_fov_rad);
  return view;
}

RenderedFrame Simulator::renderCamera(int id, bool with_masks) {
  return renderWith(renderScene(), id, with_masks);
}

RenderedFrame Simulator::renderWith(const RenderScene& scene, int id, bool with_masks) {
  if (!renderer_) renderer_ = std::make_unique<CameraRenderer>(scene);
  const std::uint64_t seed =
      mixSeed(scenario_.seed ^ mixSeed(static_cast<std::uint64_t>(cycle_) * 1000003ULL +
                                       static_cast<std::uint64_t>(id)));
  return renderer_->render(scene, cameraView(id), with_masks, seed);
}

void Simulator::requestFrame(int id) {
  (void)robot(id);
  frame_requests_.push_back(id);
}

const RenderedFrame* Simulator::lastFrame(int id) const {
  const RobotSim& r = robot(id);
  return r.frame ? &*r.frame : nullptr;
}

const GroundTruth* Simulator::lastFrameTruth(int id) const {
  const RobotSim& r = robot(id);
  return r.frame_truth ? &*r.frame_truth : nullptr;
}

void Simulator::sense() {
  const double t = time_s();
  std::optional<RenderScene> scene;  // built once per cycle, when some camera renders
  for (auto& r : robots_) {
    r->frame.reset();
    r->frame_truth.reset();
    const bool requested = std::find(frame_requests_.begin(), frame_requests_.end(),
                                     r->settings.id) != frame_requests_.end();
    Blackboard* brain = r->brain();
    if (brain == nullptr && !requested) continue;
    GroundTruth truth = groundTruth(r->settings.id);
    if (camera_enabled_) {
      if (!scene) scene = renderScene();
      r->frame = renderWith(*scene, r->settings.id, false);
      for (const auto& seen : r->frame->visible) {
        auto it = std::find_if(truth.obstacles.begin(), truth.obstacles.end(),
                               [&](const GroundTruthObstacle& o) { return o.id == seen.id; });
        if (it == truth.obstacles.end()) continue;
        it->in_view = seen.in_view;
        it->box_x_px = seen.box_x_px;
        it->box_y_px = seen.box_y_px;
        it->box_width_px = seen.box_width_px;
        it->box_height_px = seen.box_height_px;
        it->visible_fraction = seen.visible_fraction;
      }
      r->frame_truth = truth;
    }
    if (brain == nullptr) continue;
    r->last_sonar = r->sonar.measure(*world_, r->settings.id, r->pose());
    Blackboard& bb = *brain;
    bb.get<FrameInfo>() = {cycle_, t, kCycle_s};
    CameraImage& image = bb.get<CameraImage>();
    image.bgr = r->frame ? r->frame->bgr : cv::Mat();
    image.time_s = t;
    bb.get<CameraInfo>() = cameraView(r->settings.id).info;
    bb.get<JointAngles>() = {r->head.yaw_rad(), r->head.pitch_rad()};
    bb.get<SonarData>() = r->last_sonar;
    bb.get<OdometryData>().pose = r->odometry.pose();
    bb.get<GroundTruth>() = std::move(truth);
  }
  frame_requests_.clear();
}

void Simulator::think() {
  const double t = time_s();
  for (auto& r : robots_) {
    if (r->controller) {
      const ControllerOutput out =
          r->controller->update({t, r->pose(), world_->carpetHalfExtents_m()});
      r->walk_request = out.walk;
      r->head_request = out.head;
      if (out.teleport) setRobotPose(r->settings.id, *out.teleport);
    }
    if (r->cognition) {
      if (observer_ != nullptr) observer_->inputsReady(r->settings.id, *r->cognition);
      r->cognition->runCycle();
      if (observer_ != nullptr) observer_->cycleRan(r->settings.id, *r->cognition);
    } else if (r->remote) {
      r->remote->runCycle();
    }
    if (Blackboard* brain = r->brain(); brain != nullptr && !r->controller) {
      r->walk_request = brain->get<WalkRequest>();
      r->head_request = brain->get<HeadRequest>();
    }
  }
}

void Simulator::act() {
  constexpr double dt = PhysicsWorld::kStep_s;
  std::vector<Pose2D> before(robots_.size());
  for (int s = 0; s < kStepsPerCycle; ++s) {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      RobotSim& r = *robots_[i];
      before[i] = r.pose();
      const WalkRequest& v = r.walk.step(r.walk_request, dt);
      r.head.step(r.head_request, dt);
      const Eigen::Vector2d field_velocity =
          Eigen::Rotation2Dd(before[i].rotation_rad) * Eigen::Vector2d(v.vx_mps, v.vy_mps);
      r.body->SetLinearVelocity(
          b2Vec2(static_cast<float>(field_velocity.x()), static_cast<float>(field_velocity.y())));
      r.body->SetAngularVelocity(static_cast<float>(v.omega_radps));
    }
    ++steps_;
    world_->step(time_s());
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const Pose2D after = robots_[i]->pose();
      robots_[i]->odometry.addStep(before[i], after);
      records_[i].path_length_m += (after.translation_m - before[i].translation_m).norm();
    }
    updateClearance();
  }
}

void Simulator::updateClearance() {
  std::vector<Eigen::Vector2d> centres;
  centres.reserve(robots_.size());
  for (const auto& r : robots_) centres.push_back(r->pose().translation_m);
  constexpr double radius = PhysicsWorld::kRobotRadius_m;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    double nearest = records_[i].min_clearance_m;
    for (std::size_t j = 0; j < centres.size(); ++j)
      if (j != i) nearest = std::min(nearest, (centres[i] - centres[j]).norm() - 2.0 * radius);
    for (const auto& post : world_->posts())
      nearest = std::min(nearest, (centres[i] - post.centre_m).norm() - post.radius_m - radius);
    for (const auto& box : world_->boxes())
      nearest = std::min(nearest, distanceToBox(centres[i], box) - radius);
    records_[i].min_clearance_m = nearest;
  }
}

void Simulator::runCycle() {
  sense();
  think();
  act();
  ++cycle_;
  const auto& contacts = world_->contacts();
  for (; contacts_seen_ < contacts.size(); ++contacts_seen_) {
    const ContactEvent& c = contacts[contacts_seen_];
    for (auto& record : records_)
      if (record.id == c.robot_id) record.contacts.push_back(c);
  }
  for (std::size_t i = 0; i < robots_.size(); ++i)
    records_[i].trajectory.push_back({time_s(), robots_[i]->pose()});
}

void Simulator::run(const std::function<void(const Simulator&)>& after_cycle) {
  while (!finished()) {
    runCycle();
    if (after_cycle) after_cycle(*this);
  }
}

std::vector<PredicateResult> Simulator::evaluatePredicates() const {
  return sim2d::evaluatePredicates(scenario_, records_);
}

bool Simulator::passed() const {
  const auto results = evaluatePredicates();
  return std::all_of(results.begin(), results.end(),
                     [](const PredicateResult& r) { return r.passed; });
}

}  // namespace cuefusion::sim2d
