// SafeNavigateTo, HeadScan and the BehaviorControl module on constructed inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "Behavior/BehaviorControl/BehaviorControl.h"

namespace cuefusion {
namespace {

/// BehaviorControl bound to inputs the test owns; one cycle per run().
struct Harness {
  BehaviorControl behavior;
  FrameInfo frame;
  RobotPose pose;
  TrackedObstacles tracked;
  MotionRequest motion;
  HeadRequest head;
  ActivationGraph graph;
  BehaviorStatus status;

  explicit Harness(std::vector<Waypoint> waypoints, double glance_interval_s = 0.0,
                   double return_distance_m = SafeNavigateToParameters{}.return_distance_m) {
    behavior.frame.bind(frame);
    behavior.pose.bind(pose);
    behavior.obstacles.bind(tracked);
    BehaviorControlParameters p;
    p.navigate.waypoints = std::move(waypoints);
    p.navigate.return_distance_m = return_distance_m;
    p.head_scan.glance_interval_s = glance_interval_s;
    behavior.setParameters(p);
    pose.valid = true;
  }
  void run() {
    behavior.update(motion);
    behavior.update(head);
    behavior.update(graph);
    behavior.update(status);
    frame.time_s += frame.cycle_time_s;
    ++frame.cycle;
  }
  [[nodiscard]] std::string stateOf(const std::string& option) const {
    for (const auto& o : graph.options)
      if (o.option == option) return o.state;
    return "";
  }
};

TEST(SafeNavigateTo, WalksToEachWaypointInTurnAndStandsAtTheEnd) {
  Harness h({{1.0, 0.0}, {1.0, 2.0}});
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "walk");
  EXPECT_EQ(h.motion.mode, MotionRequest::Mode::walk_to_target);
  EXPECT_EQ(h.motion.target_field.translation_m, Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(h.status.waypoint_index, 0);
  EXPECT_EQ(h.status.waypoint_count, 2);

  h.pose.pose.translation_m = {0.9, 0.05};  // within the 0.15 m tolerance
  h.run();
  EXPECT_EQ(h.status.waypoint_index, 1);
  EXPECT_EQ(h.motion.target_field.translation_m, Eigen::Vector2d(1.0, 2.0));
  EXPECT_NEAR(h.motion.target_field.rotation_rad, std::atan2(1.95, 0.1), 1e-12);

  h.pose.pose.translation_m = {1.0, 1.5};  // not yet
  h.run();
  EXPECT_FALSE(h.status.finished);
  h.pose.pose.translation_m = {1.05, 1.9};
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "finished");
  EXPECT_TRUE(h.status.finished);
  EXPECT_EQ(h.motion.mode, MotionRequest::Mode::stand);
  h.pose.pose.translation_m = {1.2, 1.9};  // nudged, but within the return distance
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "finished");
  EXPECT_EQ(h.motion.mode, MotionRequest::Mode::stand);
}

TEST(SafeNavigateTo, WalksBackToTheLastWaypointWhenPushedAwayFromIt) {
  Harness h({{1.0, 0.0}, {1.0, 2.0}});
  h.pose.pose.translation_m = {1.0, 0.0};
  h.run();
  h.pose.pose.translation_m = {1.0, 2.0};
  h.run();
  ASSERT_EQ(h.stateOf("SafeNavigateTo"), "finished");
  ASSERT_GT(SafeNavigateToParameters{}.return_distance_m,
            SafeNavigateToParameters{}.arrival_tolerance_m);

  h.pose.pose.translation_m = {1.0, 2.0 - 0.4};  // backed off 0.4 m from a walker
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "walk");
  EXPECT_FALSE(h.status.finished);
  EXPECT_EQ(h.status.waypoint_index, 1);  // the last waypoint, not the first again
  EXPECT_EQ(h.motion.mode, MotionRequest::Mode::walk_to_target);
  EXPECT_EQ(h.motion.target_field.translation_m, Eigen::Vector2d(1.0, 2.0));
  EXPECT_NEAR(h.status.distance_to_waypoint_m, 0.4, 1e-12);

  // Walking back: within the return distance but not yet arrived.
  h.pose.pose.translation_m = {1.0, 2.0 - 0.25};
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "walk");
  h.pose.pose.translation_m = {1.0, 2.0 - 0.1};
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "finished");
  EXPECT_EQ(h.motion.mode, MotionRequest::Mode::stand);
}

TEST(SafeNavigateTo, StandsWhereItIsPushedWhenReturningIsOff) {
  Harness h({{1.0, 0.0}}, 0.0, 0.0);
  h.pose.pose.translation_m = {1.0, 0.0};
  h.run();
  h.pose.pose.translation_m = {0.0, 0.0};  // pushed 1 m away
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "finished");
  EXPECT_EQ(h.motion.mode, MotionRequest::Mode::stand);
}

TEST(SafeNavigateTo, StandsWhileThePoseIsUnknown) {
  Harness h({{1.0, 0.0}});
  h.pose.valid = false;
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "wait_for_pose");
  EXPECT_EQ(h.motion.mode, MotionRequest::Mode::stand);
  h.pose.valid = true;
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "walk");
}

TEST(SafeNavigateTo, NoWaypointsMeansFinishedStanding) {
  Harness h({});
  h.run();
  EXPECT_EQ(h.stateOf("SafeNavigateTo"), "finished");
  EXPECT_EQ(h.motion.mode, MotionRequest::Mode::stand);
}

TEST(HeadScan, SweepsAcrossTheWalkingDirectionWithinLimits) {
  Harness h({{2.0, 2.0}});  // 45 degrees left
  double low = 10, high = -10;
  for (int i = 0; i < 120; ++i) {  // 4 s: more than one period
    h.run();
    EXPECT_EQ(h.stateOf("HeadScan"), "sweep");
    low = std::min(low, h.head.yaw_rad);
    high = std::max(high, h.head.yaw_rad);
  }
  const auto& p = h.behavior.parameters().head_scan;
  const double walking = std::numbers::pi / 4;
  EXPECT_NEAR(low, walking - p.sweep_amplitude_rad, 0.02);
  EXPECT_NEAR(high, p.max_yaw_rad, 1e-12);  // clipped at the limit
  EXPECT_DOUBLE_EQ(h.head.pitch_rad, p.pitch_rad);
}

TEST(HeadScan, LooksAtTheSideOfANearObstacleWithHysteresis) {
  Harness h({{3.0, 0.0}});
  TrackedObstacle o;
  o.id = 1;
  o.position_m = {1.0, 0.5};  // bearing 0.46 rad, path at 0
  h.tracked.obstacles = {o};
  h.run();
  EXPECT_EQ(h.stateOf("HeadScan"), "look_at_obstacle");
  const double bearing = std::atan2(0.5, 1.0);
  EXPECT_NEAR(h.head.yaw_rad, bearing - h.behavior.parameters().head_scan.side_offset_rad, 1e-12);
  // Between near and release distance: keeps looking.
  h.tracked.obstacles[0].position_m = {1.3, 0.0};
  for (int i = 0; i < 30; ++i) h.run();
  EXPECT_EQ(h.stateOf("HeadScan"), "look_at_obstacle");
  h.tracked.obstacles[0].position_m = {1.6, 0.0};
  h.run();
  EXPECT_EQ(h.stateOf("HeadScan"), "sweep");
}

TEST(HeadScan, GlancesToEitherSideInTurn) {
  Harness h({{3.0, 0.0}}, 1.0);
  const auto& p = h.behavior.parameters().head_scan;
  std::vector<double> glances;  // the yaw of each glance, in order
  bool in_glance = false;
  for (int i = 0; i < 240; ++i) {  // 8 s
    h.run();
    const bool glancing = h.stateOf("HeadScan") == "glance";
    if (glancing && !in_glance) glances.push_back(h.head.yaw_rad);
    if (glancing) {
      EXPECT_LE(std::abs(h.head.yaw_rad), p.look_max_yaw_rad + 1e-12);
    }
    in_glance = glancing;
  }
  // At 1 s, then 1 s after each glance ends (a glance lasts glance_yaw / speed + hold = 1.2 s).
  ASSERT_GE(glances.size(), 3u);
  for (std::size_t i = 0; i < glances.size(); ++i) {
    EXPECT_NEAR(std::abs(glances[i]), p.glance_yaw_rad, 1e-12);
    if (i > 0) {
      EXPECT_LT(glances[i] * glances[i - 1], 0.0) << "sides alternate";
    }
  }
  // No glances without an interval.
  Harness never({{3.0, 0.0}});
  for (int i = 0; i < 150; ++i) {
    never.run();
    EXPECT_NE(never.stateOf("HeadScan"), "glance");
  }
}

TEST(HeadScan, GlancesMoreOftenWhileAnObstacleIsNear) {
  // Glances every 3 s, or every 0.5 s while something is nearer than crowded_distance_m.
  auto glances_in_12_s = [](double obstacle_distance_m) {
    Harness h({{5.0, 0.0}}, 3.0);
    BehaviorControlParameters p = h.behavior.parameters();
    p.head_scan.crowded_glance_interval_s = 0.5;
    p.head_scan.crowded_distance_m = 1.5;
    h.behavior.setParameters(p);
    TrackedObstacle o;
    o.id = 1;
    o.confirmed = true;
    o.position_m = {0.0, obstacle_distance_m};  // beside the robot
    h.tracked.obstacles = {o};
    int glances = 0;
    bool in_glance = false;
    for (int i = 0; i < 360; ++i) {
      h.run();
      const bool glancing = h.stateOf("HeadScan") == "glance";
      if (glancing && !in_glance) ++glances;
      in_glance = glancing;
    }
    return glances;
  };
  // A glance lasts 1.8 / 2 + 0.3 = 1.2 s (default head speed): near, one starts every 1.7 s
  // from 0.5 s (7 in 12 s); far, every 4.2 s from 3 s (3).
  EXPECT_EQ(glances_in_12_s(1.0), 7);
  EXPECT_EQ(glances_in_12_s(2.5), 3);
}

TEST(HeadScan, LooksAtTheNearTrackUnseenLongest) {
  Harness h({{3.0, 0.0}});
  TrackedObstacle seen;
  seen.id = 1;
  seen.position_m = {0.6, -0.2};  // nearest, seen every cycle
  TrackedObstacle stale;
  stale.id = 2;
  stale.position_m = {0.2, 1.0};  // beside, left, not seen since t = 0
  h.tracked.obstacles = {seen, stale};
  for (int i = 0; i < 30; ++i) {  // 1 s
    h.tracked.obstacles[0].last_seen_s = h.frame.time_s;
    h.run();
  }
  EXPECT_EQ(h.stateOf("HeadScan"), "look_at_obstacle");
  const double bearing = std::atan2(1.0, 0.2);
  EXPECT_NEAR(h.head.yaw_rad, bearing - h.behavior.parameters().head_scan.side_offset_rad, 1e-9);
  // Once it is seen again, back to the nearest one (after min_target_s).
  for (int i = 0; i < 15; ++i) {
    h.tracked.obstacles[0].last_seen_s = h.frame.time_s;
    h.tracked.obstacles[1].last_seen_s = h.frame.time_s;
    h.run();
  }
  EXPECT_LT(h.head.yaw_rad, 0.0);
}

TEST(HeadScan, LooksAtAWalkerComingAtTheRobotBeforeTheNearestTrack) {
  // A still track ahead-right (0.9 m) is the nearest; a confirmed walker on the left (1.02 m)
  // comes at the robot's path at 0.25 m/s (nearest approach within 2 s: 0.54 m). Both are
  // seen every cycle.
  auto yaw_after_1s = [](double threat_horizon_s) {
    Harness h({{3.0, 0.0}});
    BehaviorControlParameters p = h.behavior.parameters();
    p.head_scan.threat_horizon_s = threat_horizon_s;
    h.behavior.setParameters(p);
    TrackedObstacle still;
    still.id = 1;
    still.position_m = {0.85, -0.3};
    still.confirmed = true;
    TrackedObstacle coming;
    coming.id = 2;
    coming.position_m = {0.2, 1.0};
    coming.velocity_mps = {0.0, -0.25};
    coming.confirmed = true;
    h.tracked.obstacles = {still, coming};
    for (int i = 0; i < 30; ++i) {
      for (auto& o : h.tracked.obstacles) o.last_seen_s = h.frame.time_s;
      h.run();
    }
    EXPECT_EQ(h.stateOf("HeadScan"), "look_at_obstacle");
    return h.head.yaw_rad;
  };
  EXPECT_GT(yaw_after_1s(2.0), 1.0);  // towards the walker on the left
  EXPECT_LT(yaw_after_1s(0.0), 0.0);  // without threats: the nearest, on the right
}

/// Sets the head survey's amplitude (0: off).
void surveyAmplitude(Harness& h, double amplitude_rad) {
  BehaviorControlParameters p = h.behavior.parameters();
  p.head_scan.survey_amplitude_rad = amplitude_rad;
  h.behavior.setParameters(p);
}
void surveyOn(Harness& h) { surveyAmplitude(h, 1.8); }

TEST(HeadScan, StandingSurveysTheWholeHeadRangeAndWalkingSweepsThePath) {
  Harness standing({});  // no waypoints: finished, standing
  surveyOn(standing);
  const auto& p = standing.behavior.parameters().head_scan;
  double low = 10, high = -10;
  for (int i = 0; i < 200; ++i) {  // more than one survey period
    standing.run();
    EXPECT_EQ(standing.stateOf("HeadScan"), "survey");
    low = std::min(low, standing.head.yaw_rad);
    high = std::max(high, standing.head.yaw_rad);
  }
  EXPECT_NEAR(low, -p.survey_amplitude_rad, 0.01);
  EXPECT_NEAR(high, p.survey_amplitude_rad, 0.01);

  Harness walking({{3.0, 0.0}});
  surveyOn(walking);
  for (int i = 0; i < 120; ++i) {
    walking.run();
    EXPECT_EQ(walking.stateOf("HeadScan"), "sweep");
    EXPECT_LE(std::abs(walking.head.yaw_rad), p.sweep_amplitude_rad + 1e-12);
  }

  Harness off({});  // survey off: standing sweeps straight ahead as walking does
  surveyAmplitude(off, 0.0);
  for (int i = 0; i < 120; ++i) {
    off.run();
    EXPECT_EQ(off.stateOf("HeadScan"), "sweep");
    EXPECT_LE(std::abs(off.head.yaw_rad), p.sweep_amplitude_rad + 1e-12);
  }
}

TEST(HeadScan, StandingLooksOnlyAtAThreatOrATrackGoneUnseen) {
  Harness h({});
  surveyOn(h);
  TrackedObstacle still;  // near, still, seen every cycle: the survey goes on
  still.id = 1;
  still.position_m = {0.9, -0.5};
  still.confirmed = true;
  h.tracked.obstacles = {still};
  for (int i = 0; i < 60; ++i) {
    h.tracked.obstacles[0].last_seen_s = h.frame.time_s;
    h.run();
    EXPECT_EQ(h.stateOf("HeadScan"), "survey");
  }
  // Unseen for refresh_after_s: looked at.
  for (int i = 0; i < 20; ++i) h.run();
  EXPECT_EQ(h.stateOf("HeadScan"), "look_at_obstacle");
  EXPECT_LT(h.head.yaw_rad, 0.0);
  // Seen again (and min_look_s over): back to the survey.
  for (int i = 0; i < 20; ++i) {
    h.tracked.obstacles[0].last_seen_s = h.frame.time_s;
    h.run();
  }
  EXPECT_EQ(h.stateOf("HeadScan"), "survey");
  // A walker coming at the standing robot from the left, seen every cycle: looked at.
  TrackedObstacle coming;
  coming.id = 2;
  coming.position_m = {0.1, 1.0};
  coming.velocity_mps = {0.0, -0.25};
  coming.confirmed = true;
  h.tracked.obstacles.push_back(coming);
  for (int i = 0; i < 20; ++i) {
    for (auto& o : h.tracked.obstacles) o.last_seen_s = h.frame.time_s;
    h.run();
  }
  EXPECT_EQ(h.stateOf("HeadScan"), "look_at_obstacle");
  EXPECT_GT(h.head.yaw_rad, 1.0);
}

TEST(BehaviorControl, RecordsTheOptionGraphEachCycle) {
  Harness h({{3.0, 0.0}});
  h.run();
  ASSERT_EQ(h.graph.options.size(), 3u);
  EXPECT_EQ(h.graph.options[0].option, "Navigate");
  EXPECT_EQ(h.graph.options[0].depth, 0);
  EXPECT_EQ(h.graph.options[1].option, "SafeNavigateTo");
  EXPECT_EQ(h.graph.options[1].state, "walk");
  EXPECT_EQ(h.graph.options[2].option, "HeadScan");
  EXPECT_EQ(h.graph.options[2].depth, 1);
  for (int i = 0; i < 30; ++i) h.run();
  EXPECT_NEAR(h.graph.options[2].option_time_s, 30 * h.frame.cycle_time_s, 1e-9);
}

}  // namespace
}  // namespace cuefusion
