#include <gtest/gtest.h>

#include "Sim2D/Scenario/Predicates.h"

namespace cuefusion::sim2d {
namespace {

struct Fixture {
  ScenarioSettings scenario;
  std::vector<RobotRecord> records;
  Fixture() {
    RobotSettings robot;
    robot.id = 0;
    robot.has_target = true;
    robot.target = {2.0, 0.0, 0.3};
    scenario.robots = {robot};
    scenario.duration_s = 20.0;
    RobotRecord record;
    record.id = 0;
    for (int i = 0; i <= 20; ++i)  // 0.1 m/s along x: inside the zone (x >= 1.7) from 17 s
      record.trajectory.push_back({static_cast<double>(i), {{0.1 * i, 0.0}, 0.0}});
    record.min_clearance_m = 0.12;
    records = {record};
  }
  PredicateResult evaluate(const PredicateSettings& p) {
    scenario.predicates = {p};
    return evaluatePredicates(scenario, records).front();
  }
};

PredicateSettings predicate(const std::string& type, double by_s = 20.0) {
  PredicateSettings p;
  p.type = type;
  p.robot = 0;
  p.by_s = by_s;
  return p;
}

TEST(Predicates, ReachTargetHoldsOnlyWhenInsideByTheDeadline) {
  Fixture f;
  EXPECT_TRUE(f.evaluate(predicate("reach_target", 17.0)).passed);
  EXPECT_FALSE(f.evaluate(predicate("reach_target", 16.5)).passed);
  PredicateSettings elsewhere = predicate("reach_target");
  elsewhere.has_zone = true;
  elsewhere.zone = {0.0, 1.0, 0.5};  // never within 0.5 m of (0, 1)
  EXPECT_FALSE(f.evaluate(elsewhere).passed);
  elsewhere.zone = {0.5, 0.0, 0.05};
  EXPECT_TRUE(f.evaluate(elsewhere).passed);
}

TEST(Predicates, NoCollisionFailsOnAnyNonBallContact) {
  Fixture f;
  EXPECT_TRUE(f.evaluate(predicate("no_collision")).passed);
  f.records[0].contacts.push_back({3.0, 0, {EntityKind::ball, 0}, Eigen::Vector2d::Zero()});
  EXPECT_TRUE(f.evaluate(predicate("no_collision")).passed) << "the ball is not a collision";
  f.records[0].contacts.push_back({4.0, 0, {EntityKind::robot, 3}, Eigen::Vector2d::Zero()});
  const PredicateResult r = f.evaluate(predicate("no_collision"));
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.detail, "1 collision(s)");
}

TEST(Predicates, MinClearanceComparesWithTheRecordedMinimum) {
  Fixture f;
  PredicateSettings p = predicate("min_clearance");
  p.min_m = 0.1;
  EXPECT_TRUE(f.evaluate(p).passed);
  p.min_m = 0.15;
  EXPECT_FALSE(f.evaluate(p).passed);
}

}  // namespace
}  // namespace cuefusion::sim2d
