#pragma once
// The Box2D side of Sim2D: zero gravity, seen from above. Static walls (carpet barriers),
// goal posts and nets, desks and boxes; dynamic robots and ball. Every contact start of a
// robot is recorded with its time and partner.

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "Representations/Pose2D.h"
#include "Sim2D/Scenario/ScenarioConfig.h"

namespace cuefusion::sim2d {

/// What a Box2D fixture stands for.
enum class EntityKind { robot, wall, goal_post, net, box, ball };

/// Lower-case name of an entity kind ("robot", "goal_post", ...).
const char* entityKindName(EntityKind kind);

/// A Box2D fixture's meaning: its kind and id (robot id, obstacle id, post index).
struct Entity {
  EntityKind kind = EntityKind::wall;
  int id = 0;
};

/// One contact start between a robot and something else.
struct ContactEvent {
  double time_s = 0.0;
  int robot_id = 0;
  Entity partner;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< robot centre at contact, field frame
};

/// A static circular obstacle (goal post).
struct StaticCircle {
  int id = 0;
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double radius_m = 0.05;
};

/// A line segment of a goal net (static, thin).
struct NetSegment {
  Eigen::Vector2d a_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d b_m = Eigen::Vector2d::Zero();
};

/// The Box2D world of one simulation.
class PhysicsWorld {
 public:
  /// Robot footprint: a circle (see docs/sim2d.md for why not a rectangle).
  static constexpr double kRobotRadius_m = 0.15;
  static constexpr double kRobotMass_kg = 5.2;
  static constexpr double kStep_s = 1.0 / 60.0;

  explicit PhysicsWorld(const ScenarioSettings& scenario);
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;
  ~PhysicsWorld();

  /// Adds a robot's body (a dynamic circle); the body keeps the robot's id.
  b2Body* addRobot(int id, const Pose2D& pose);
  /// One physics step of kStep_s; contacts starting in it are stamped with time_s.
  void step(double time_s);

  [[nodiscard]] const b2World& world() const { return *world_; }
  [[nodiscard]] b2Body* ball() const { return ball_; }
  [[nodiscard]] const std::vector<ContactEvent>& contacts() const { return contacts_; }
  [[nodiscard]] const std::vector<StaticCircle>& posts() const { return posts_; }
  [[nodiscard]] const std::vector<NetSegment>& nets() const { return nets_; }
  [[nodiscard]] const std::vector<ObstacleSettings>& boxes() const { return boxes_; }
  /// Inner half extents of the barrier walls (the carpet), field frame.
  [[nodiscard]] Eigen::Vector2d carpetHalfExtents_m() const { return carpet_half_m_; }
  /// The entity a fixture stands for.
  [[nodiscard]] Entity entityOf(const b2Fixture* fixture) const;

 private:
  class ContactRecorder;
  b2Fixture* addFixture(b2Body* body, const b2Shape& shape, Entity entity, float density,
                        float friction, float restitution);
  void buildWalls(const FieldDimensions& field);
  void buildGoals(const FieldDimensions& field);
  void buildBoxes(const std::vector<ObstacleSettings>& boxes);
  void buildBall(const BallSettings& ball);
  void recordContact(b2Contact* contact);

  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactRecorder> recorder_;
  std::vector<Entity> entities_;  ///< fixture user data = index + 1
  std::vector<ContactEvent> contacts_;
  std::vector<StaticCircle> posts_;
  std::vector<NetSegment> nets_;
  std::vector<ObstacleSettings> boxes_;
  Eigen::Vector2d carpet_half_m_ = Eigen::Vector2d::Zero();
  b2Body* ball_ = nullptr;
  double now_s_ = 0.0;
};

}  // namespace cuefusion::sim2d
