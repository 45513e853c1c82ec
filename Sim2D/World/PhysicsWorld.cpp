#include "Sim2D/World/PhysicsWorld.h"

#include <numbers>

#include "Sim2D/Camera/FieldGeometry.h"

namespace cuefusion::sim2d {

const char* entityKindName(EntityKind kind) {
  switch (kind) {
    case EntityKind::robot:
      return "robot";
    case EntityKind::wall:
      return "wall";
    case EntityKind::goal_post:
      return "goal_post";
    case EntityKind::net:
      return "net";
    case EntityKind::box:
      return "box";
    case EntityKind::ball:
      return "ball";
  }
  return "unknown";
}

/// Box2D calls BeginContact when two fixtures start touching.
class PhysicsWorld::ContactRecorder : public b2ContactListener {
 public:
  explicit ContactRecorder(PhysicsWorld& owner) : owner_(owner) {}
  void BeginContact(b2Contact* contact) override { owner_.recordContact(contact); }

 private:
  PhysicsWorld& owner_;
};

PhysicsWorld::PhysicsWorld(const ScenarioSettings& scenario)
    : world_(std::make_unique<b2World>(b2Vec2(0.0F, 0.0F))),
      recorder_(std::make_unique<ContactRecorder>(*this)) {
  // Fixture user data points into entities_; reserve so it never moves.
  entities_.reserve(64 + scenario.robots.size() + scenario.obstacles.size());
  world_->SetContactListener(recorder_.get());
  buildWalls(scenario.location.field);
  if (scenario.location.goals) buildGoals(scenario.location.field);
  buildBoxes(scenario.obstacles);
  if (scenario.ball.enabled) buildBall(scenario.ball);
}

PhysicsWorld::~PhysicsWorld() = default;

b2Fixture* PhysicsWorld::addFixture(b2Body* body, const b2Shape& shape, Entity entity,
                                    float density, float friction, float restitution) {
  entities_.push_back(entity);
  b2FixtureDef def;
  def.shape = &shape;
  def.density = density;
  def.friction = friction;
  def.restitution = restitution;
  def.userData.pointer = entities_.size();
  return body->CreateFixture(&def);
}

Entity PhysicsWorld::entityOf(const b2Fixture* fixture) const {
  // b2Fixture::GetUserData has no const overload in Box2D 2.4.
  const auto index = const_cast<b2Fixture*>(fixture)->GetUserData().pointer;
  return index == 0 ? Entity{} : entities_[index - 1];
}

void PhysicsWorld::buildWalls(const FieldDimensions& field) {
  carpet_half_m_ = carpetHalfExtents(field);  // as the renderer and the walker's check see it
  b2BodyDef def;
  b2Body* body = world_->CreateBody(&def);
  const float hx = static_cast<float>(carpet_half_m_.x());
  const float hy = static_cast<float>(carpet_half_m_.y());
  constexpr float kThickness = 0.1F;
  auto wall = [&](float cx, float cy, float half_x, float half_y, int id) {
    b2PolygonShape shape;
    shape.SetAsBox(half_x, half_y, b2Vec2(cx, cy), 0.0F);
    addFixture(body, shape, {EntityKind::wall, id}, 0.0F, 0.3F, 0.0F);
  };
  wall(0.0F, hy + kThickness, hx + 2 * kThickness, kThickness, 0);
  wall(0.0F, -hy - kThickness, hx + 2 * kThickness, kThickness, 1);
  wall(hx + kThickness, 0.0F, kThickness, hy, 2);
  wall(-hx - kThickness, 0.0F, kThickness, hy, 3);
}

void PhysicsWorld::buildGoals(const FieldDimensions& field) {
  b2BodyDef def;
  b2Body* body = world_->CreateBody(&def);
  const double gx = 0.5 * field.length_m;
  const double gy = 0.5 * field.goal_width_m;
  int id = 0;
  for (double side : {1.0, -1.0}) {
    for (double y : {gy, -gy}) {
      StaticCircle post{id, {side * gx, y}, 0.5 * field.goal_post_diameter_m};
      b2CircleShape shape;
      shape.m_p.Set(static_cast<float>(post.centre_m.x()), static_cast<float>(post.centre_m.y()));
      shape.m_radius = static_cast<float>(post.radius_m);
      addFixture(body, shape, {EntityKind::goal_post, id}, 0.0F, 0.3F, 0.2F);
      posts_.push_back(post);
      ++id;
    }
    // Net: back and two sides, behind the goal line.
    const double back = side * (gx + field.goal_depth_m);
    const Eigen::Vector2d corners[4] = {{side * gx, gy}, {back, gy}, {back, -gy}, {side * gx, -gy}};
    for (int i = 0; i < 3; ++i) {
      NetSegment segment{corners[i], corners[i + 1]};
      b2EdgeShape shape;
      shape.SetTwoSided(
          b2Vec2(static_cast<float>(segment.a_m.x()), static_cast<float>(segment.a_m.y())),
          b2Vec2(static_cast<float>(segment.b_m.x()), static_cast<float>(segment.b_m.y())));
      addFixture(body, shape, {EntityKind::net, static_cast<int>(nets_.size())}, 0.0F, 0.5F, 0.0F);
      nets_.push_back(segment);
    }
  }
}

void PhysicsWorld::buildBoxes(const std::vector<ObstacleSettings>& boxes) {
  for (const auto& box : boxes) {
    b2BodyDef def;
    def.position.Set(static_cast<float>(box.pose[0]), static_cast<float>(box.pose[1]));
    def.angle = static_cast<float>(box.pose[2]);
    b2Body* body = world_->CreateBody(&def);
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(0.5 * box.size_m[0]),
                   static_cast<float>(0.5 * box.size_m[1]));
    addFixture(body, shape, {EntityKind::box, box.id}, 0.0F, 0.3F, 0.0F);
    boxes_.push_back(box);
  }
}

void PhysicsWorld::buildBall(const BallSettings& ball) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(ball.position_m[0]), static_cast<float>(ball.position_m[1]));
  def.linearVelocity.Set(static_cast<float>(ball.velocity_mps[0]),
                         static_cast<float>(ball.velocity_mps[1]));
  def.linearDamping = static_cast<float>(ball.linear_damping);
  def.angularDamping = 1.0F;
  def.bullet = true;
  ball_ = world_->CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(ball.radius_m);
  const double area = std::numbers::pi * ball.radius_m * ball.radius_m;
  addFixture(ball_, shape, {EntityKind::ball, 0}, static_cast<float>(0.05 / area), 0.2F, 0.6F);
}

b2Body* PhysicsWorld::addRobot(int id, const Pose2D& pose) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(pose.translation_m.x()),
                   static_cast<float>(pose.translation_m.y()));
  def.angle = static_cast<float>(pose.rotation_rad);
  b2Body* body = world_->CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(kRobotRadius_m);
  const double area = std::numbers::pi * kRobotRadius_m * kRobotRadius_m;
  addFixture(body, shape, {EntityKind::robot, id}, static_cast<float>(kRobotMass_kg / area), 0.3F,
             0.0F);
  return body;
}

void PhysicsWorld::recordContact(b2Contact* contact) {
  const Entity a = entityOf(contact->GetFixtureA());
  const Entity b = entityOf(contact->GetFixtureB());
  auto record = [&](const Entity& robot, const Entity& partner, const b2Fixture* fixture) {
    const b2Vec2 p = fixture->GetBody()->GetPosition();
    contacts_.push_back({now_s_, robot.id, partner, {p.x, p.y}});
  };
  if (a.kind == EntityKind::robot) record(a, b, contact->GetFixtureA());
  if (b.kind == EntityKind::robot) record(b, a, contact->GetFixtureB());
}

void PhysicsWorld::step(double time_s) {
  now_s_ = time_s;
  world_->Step(static_cast<float>(kStep_s), 8, 3);
}

}  // namespace cuefusion::sim2d
