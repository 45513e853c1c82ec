// CollisionContext: what robot 0 knew about a robot before it touched it.
#include "Apps/Common/CollisionContext.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cuefusion::app {
namespace {

GroundTruth robotAt(int id, double x, double y) {
  GroundTruth truth;
  truth.valid = true;
  GroundTruthObstacle o;
  o.id = id;
  o.position_m = {x, y};
  o.distance_m = o.position_m.norm();
  truth.obstacles.push_back(o);
  return truth;
}

TrackedObstacles trackAt(double x, double y, bool confirmed = true) {
  TrackedObstacles tracks;
  TrackedObstacle t;
  t.position_m = {x, y};
  t.confirmed = confirmed;
  tracks.obstacles.push_back(t);
  return tracks;
}

TEST(CollisionContext, CountsTheTimeSinceTrackedAndTooNear) {
  CollisionContext context;
  // Tracked at 1.0 m ahead, then it moves beside the robot and nearer, untracked.
  context.add(0.0, trackAt(1.0, 0.0), robotAt(3, 1.0, 0.0));
  context.add(0.5, trackAt(0.8, 0.1), robotAt(3, 0.6, 0.2));  // 0.22 m off: still its track
  context.add(1.0, TrackedObstacles{}, robotAt(3, 0.0, 0.4));
  context.add(2.5, trackAt(0.0, -0.4), robotAt(3, 0.0, 0.3));  // a track on the wrong side
  const auto c = context.partner(3);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->bearing_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(c->distance_m, 0.3, 1e-12);
  ASSERT_TRUE(c->untracked_s.has_value());
  EXPECT_NEAR(*c->untracked_s, 2.0, 1e-12);  // last tracked at 0.5 s
  EXPECT_NEAR(c->too_near_s, 1.5, 1e-12);    // nearer than 0.45 m since 1.0 s
}

TEST(CollisionContext, NeverTrackedTentativeTracksAndGapsInTheNearness) {
  CollisionContext context;
  context.add(0.0, trackAt(0.4, 0.0, false), robotAt(1, 0.4, 0.0));  // tentative: not a track
  context.add(1.0, TrackedObstacles{}, robotAt(1, 0.5, 0.0));        // out of the blind range
  context.add(1.5, TrackedObstacles{}, robotAt(1, 0.3, 0.0));
  const auto c = context.partner(1);
  ASSERT_TRUE(c.has_value());
  EXPECT_FALSE(c->untracked_s.has_value());
  EXPECT_NEAR(c->too_near_s, 0.0, 1e-12);        // nearer again only since this cycle
  EXPECT_FALSE(context.partner(2).has_value());  // never in the truth
  // Static obstacles are not robots; a robot missing from the latest truth is not reported.
  GroundTruth post = robotAt(5, 0.3, 0.0);
  post.obstacles[0].is_robot = false;
  context.add(2.0, TrackedObstacles{}, post);
  EXPECT_FALSE(context.partner(5).has_value());
  EXPECT_FALSE(context.partner(1).has_value());
}

}  // namespace
}  // namespace cuefusion::app
