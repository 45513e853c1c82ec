#include <gtest/gtest.h>

#include "Sim2D/Simulator.h"
#include "SimTestScenes.h"

namespace cuefusion::sim2d {
namespace {

TEST(Collisions, TwoRobotsWalkingIntoEachOtherCountOneContactEach) {
  ScenarioSettings s = test::quietScene(8.0);
  s.robots = {test::goTo(0, -1.0, 0.0, 0.0, 1.0, 0.0), test::goTo(1, 1.0, 0.0, M_PI, -1.0, 0.0)};
  Simulator sim(s, test::noCognition());
  sim.run();
  for (const auto& record : sim.records()) {
    ASSERT_GE(record.collisions(), 1) << "robot " << record.id;
    const ContactEvent& first = record.contacts.front();
    EXPECT_EQ(first.partner.kind, EntityKind::robot);
    EXPECT_EQ(first.partner.id, 1 - record.id);
    // They meet in the middle after walking ~0.85 m each (acceleration ramp included).
    EXPECT_GT(first.time_s, 3.0);
    EXPECT_LT(first.time_s, 5.0);
    EXPECT_LT(record.min_clearance_m, 0.01);
  }
}

TEST(Collisions, WallBoxAndPostContactsNamePartner) {
  ScenarioSettings s = test::quietScene(6.0);
  ObstacleSettings box;
  box.id = 100;
  box.pose = {0.0, 2.0, 0.0};
  box.size_m = {0.6, 0.6};
  s.obstacles = {box};
  s.robots = {test::goTo(0, -3.0, 3.0, M_PI / 2, -3.0, 5.0),  // into the +y wall at 3.7
              test::goTo(1, 0.0, 1.0, M_PI / 2, 0.0, 3.0),    // into the box
              test::goTo(2, 3.8, 0.75, 0.0, 5.0, 0.75)};      // into the goal post at (4.5, 0.75)
  Simulator sim(s, test::noCognition());
  sim.run();
  const auto& r = sim.records();
  ASSERT_GE(r[0].collisions(), 1);
  EXPECT_EQ(r[0].contacts.front().partner.kind, EntityKind::wall);
  ASSERT_GE(r[1].collisions(), 1);
  EXPECT_EQ(r[1].contacts.front().partner.kind, EntityKind::box);
  EXPECT_EQ(r[1].contacts.front().partner.id, 100);
  ASSERT_GE(r[2].collisions(), 1);
  EXPECT_EQ(r[2].contacts.front().partner.kind, EntityKind::goal_post);
  // Walls are not part of the clearance; the box and the post are.
  EXPECT_GT(r[0].min_clearance_m, 1.0);
  EXPECT_LT(r[1].min_clearance_m, 0.01);
  EXPECT_LT(r[2].min_clearance_m, 0.01);
}

TEST(Collisions, BallContactsAreCountedSeparately) {
  ScenarioSettings s = test::quietScene(6.0);
  s.ball.enabled = true;
  s.ball.position_m = {0.0, 0.0};
  s.robots = {test::goTo(0, -1.0, 0.0, 0.0, 1.0, 0.0)};
  Simulator sim(s, test::noCognition());
  sim.run();
  EXPECT_GE(sim.records()[0].ballContacts(), 1);
  EXPECT_EQ(sim.records()[0].collisions(), 0);
  EXPECT_GT(sim.world().ball()->GetPosition().x, 0.2) << "the ball was pushed";
}

TEST(Collisions, RobotsApartHaveNoContactsAndTheirClearance) {
  ScenarioSettings s = test::quietScene(3.0);
  s.robots = {test::robotAt(0, -1.0, 0.0, 0.0), test::robotAt(1, 1.0, 0.0, 0.0)};
  Simulator sim(s, test::noCognition());
  sim.run();
  for (const auto& record : sim.records()) {
    EXPECT_TRUE(record.contacts.empty());
    EXPECT_NEAR(record.min_clearance_m, 2.0 - 2 * PhysicsWorld::kRobotRadius_m, 1e-5);
  }
}

}  // namespace
}  // namespace cuefusion::sim2d
