// PotentialFieldWalker on constructed inputs and in a closed loop on a kinematic robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "Framework/Math/DirectionSectors.h"
#include "Framework/Math/Pose2DMath.h"
#include "Modules/Motion/PotentialFieldWalker/PotentialFieldWalker.h"

namespace cuefusion {
namespace {

/// A static or moving obstacle in field coordinates.
struct WorldObstacle {
  int id;
  Eigen::Vector2d position;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double velocity_sigma = 0.0;  ///< std the track reports for its velocity (per axis)
};

/// The walker bound to inputs the test owns.
struct Harness {
  PotentialFieldWalker walker;
  FrameInfo frame;
  MotionRequest motion;
  RobotPose pose;
  KnownFieldStructure field;  // the SPL field
  TrackedObstacles tracked;
  WalkRequest out;

  Harness() {
    walker.frame.bind(frame);
    walker.motion.bind(motion);
    walker.pose.bind(pose);
    walker.field.bind(field);
    walker.obstacles.bind(tracked);
    motion.mode = MotionRequest::Mode::walk_to_target;
    pose.valid = true;
  }
  void target(double x, double y) { motion.target_field.translation_m = {x, y}; }
  void obstacle(int id, double x, double y, double sigma = 0.0,
                const Eigen::Vector2d& v = Eigen::Vector2d(0, 0), double velocity_sigma = 0.0) {
    TrackedObstacle o;
    o.id = id;
    o.position_m = {x, y};
    o.velocity_mps = v;
    o.position_covariance = Eigen::Matrix2d::Identity() * sigma * sigma;
    o.velocity_covariance = Eigen::Matrix2d::Identity() * velocity_sigma * velocity_sigma;
    o.updates = 10;
    tracked.obstacles.push_back(o);
  }
  WalkRequest run() {
    walker.update(out);
    frame.time_s += frame.cycle_time_s;
    ++frame.cycle;
    return out;
  }
};

/// Result of a closed-loop run.
struct LoopResult {
  bool reached = false;
  double min_centre_distance_m = 1e9;
  std::vector<Eigen::Vector2d> path;
  std::vector<double> headings;  ///< robot heading after each step
};

/// Integrates the walk command on an exact kinematic robot (no slip) for `seconds`.
LoopResult simulate(Harness& h, std::vector<WorldObstacle> world, double seconds,
                    double tolerance_m, double noise_m = 0.0, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  LoopResult run;
  const double dt = h.frame.cycle_time_s;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    h.tracked.obstacles.clear();
    for (auto& o : world) {
      const Eigen::Vector2d rel = inverseTransformPoint(h.pose.pose, o.position);
      const Eigen::Vector2d measured = rel + Eigen::Vector2d(noise(rng), noise(rng)) * noise_m;
      const Eigen::Vector2d v = Eigen::Rotation2Dd(-h.pose.pose.rotation_rad) * o.velocity;
      h.obstacle(o.id, measured.x(), measured.y(), std::max(noise_m, 0.02), v, o.velocity_sigma);
      run.min_centre_distance_m = std::min(run.min_centre_distance_m, rel.norm());
    }
    const WalkRequest w = h.run();
    Pose2D& p = h.pose.pose;
    p.translation_m +=
        Eigen::Rotation2Dd(p.rotation_rad) * Eigen::Vector2d(w.vx_mps, w.vy_mps) * dt;
    p.rotation_rad = normalizeAngle(p.rotation_rad + w.omega_radps * dt);
    for (auto& o : world) o.position += o.velocity * dt;
    run.path.push_back(p.translation_m);
    run.headings.push_back(p.rotation_rad);
    if ((p.translation_m - h.motion.target_field.translation_m).norm() < tolerance_m) {
      run.reached = true;
      break;
    }
  }
  return run;
}

double ellipsoid(const WalkRequest& w, const PotentialFieldParameters& p) {
  const double ax = w.vx_mps >= 0 ? p.max_forward_mps : p.max_backward_mps;
  return std::pow(w.vx_mps / ax, 2) + std::pow(w.vy_mps / p.max_sideways_mps, 2) +
         std::pow(w.omega_radps / p.max_turn_radps, 2);
}

TEST(PotentialFieldWalker, FreePathWalksStraightAtTargetAtMaxSpeed) {
  Harness h;
  h.target(3.0, 0.0);
  const WalkRequest w = h.run();
  EXPECT_DOUBLE_EQ(w.vx_mps, h.walker.parameters().max_forward_mps);
  EXPECT_DOUBLE_EQ(w.vy_mps, 0.0);
  EXPECT_DOUBLE_EQ(w.omega_radps, 0.0);
}

TEST(PotentialFieldWalker, TargetInFieldCoordinatesGoesThroughRobotPose) {
  Harness h;
  h.pose.pose = {{1.0, 1.0}, std::numbers::pi / 2};  // facing +y
  h.target(1.0, -2.0);                               // straight behind the robot
  const WalkRequest w = h.run();
  // Walks backwards while turning (at the turn share of the limit) to face it.
  const auto& p = h.walker.parameters();
  EXPECT_LT(w.vx_mps, 0.0);
  EXPECT_NEAR(std::abs(w.vy_mps), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(w.omega_radps), p.max_turn_share * p.max_turn_radps, 1e-9);
  EXPECT_NEAR(w.vx_mps, -p.max_backward_mps * std::sqrt(1 - std::pow(p.max_turn_share, 2)), 1e-9);
  Harness ahead;
  ahead.pose.pose = h.pose.pose;
  ahead.target(1.0, 4.0);
  EXPECT_DOUBLE_EQ(ahead.run().vx_mps, p.max_forward_mps);
}

TEST(PotentialFieldWalker, FacingDirectionIsSmoothed) {
  Harness h;
  h.target(0.0, 3.0);  // 90 degrees left
  const double first = h.run().omega_radps;
  EXPECT_GT(first, 0.0);
  h.target(3.0, 0.0);  // now straight ahead: the facing direction follows gradually
  const double second = h.run().omega_radps;
  EXPECT_GT(second, 0.0);
  EXPECT_LE(second, first);
  // After 1.5 s (three time constants; before the stagnation escape could start).
  for (int i = 0; i < 44; ++i) h.run();
  const double later = h.run().omega_radps;
  EXPECT_GT(later, 0.0);
  EXPECT_LT(later, 0.1);
}

TEST(PotentialFieldWalker, StandRequestGivesZeroAndInvalidPoseIsCounted) {
  Harness h;
  h.target(3.0, 0.0);
  h.motion.mode = MotionRequest::Mode::stand;
  WalkRequest w = h.run();
  EXPECT_EQ(w.vx_mps, 0.0);
  h.motion.mode = MotionRequest::Mode::walk_to_target;
  h.pose.valid = false;
  w = h.run();
  EXPECT_EQ(w.vx_mps, 0.0);
  EXPECT_EQ(h.walker.invalidInputCycles(), 1);
  h.pose.valid = true;
  h.target(std::nan(""), 0.0);
  w = h.run();
  EXPECT_EQ(w.vx_mps, 0.0);
  EXPECT_EQ(h.walker.invalidInputCycles(), 2);
}

TEST(PotentialFieldWalker, YoungTracksAreIgnored) {
  Harness h;
  h.target(3.0, 0.0);
  h.obstacle(1, 0.25, 0.0);  // inside the safety radius
  h.tracked.obstacles[0].updates = h.walker.parameters().min_track_updates - 1;
  EXPECT_DOUBLE_EQ(h.run().vx_mps, h.walker.parameters().max_forward_mps);
  h.tracked.obstacles[0].updates = h.walker.parameters().min_track_updates;
  h.run();
  EXPECT_TRUE(h.walker.lastStep().safety_stop);
}

TEST(PotentialFieldWalker, NonFiniteObstacleIsSkippedAndCounted) {
  Harness h;
  h.target(3.0, 0.0);
  h.obstacle(1, std::nan(""), 0.0);
  const WalkRequest w = h.run();
  EXPECT_DOUBLE_EQ(w.vx_mps, h.walker.parameters().max_forward_mps);
  EXPECT_EQ(h.walker.navigator().rejectedObstacles(), 1);
}

TEST(PotentialFieldWalker, ObstacleAheadDeflectsAwayFromItsSide) {
  Harness h;
  h.target(3.0, 0.0);
  h.obstacle(7, 1.0, 0.08);  // slightly left of the path
  const WalkRequest w = h.run();
  EXPECT_TRUE(h.walker.lastStep().detouring);
  EXPECT_LT(h.walker.lastStep().direction.y(), 0.0);  // goes right
  EXPECT_LT(w.omega_radps, 0.0);
  EXPECT_EQ(h.walker.navigator().committedSide(7), PassSide::right);
}

TEST(PotentialFieldWalker, ObstacleAheadKeepsClearanceInClosedLoop) {
  Harness h;
  h.target(4.0, 0.2);
  const LoopResult run = simulate(h, {{1, {2.0, 0.1}}}, 40.0, 0.05);
  EXPECT_TRUE(run.reached);
  const auto& p = h.walker.parameters();
  // Footprints never touch and the wanted margin is (nearly) kept.
  EXPECT_GT(run.min_centre_distance_m,
            p.robot_radius_m + p.obstacle_radius_m + 0.5 * p.clearance_margin_m);
}

TEST(PotentialFieldWalker, UncertaintyInflatesTheObstacle) {
  Harness certain;
  certain.target(3.0, 0.0);
  certain.obstacle(1, 1.0, 0.45, 0.01);
  certain.run();
  EXPECT_FALSE(certain.walker.lastStep().detouring);
  Harness uncertain;
  uncertain.target(3.0, 0.0);
  uncertain.obstacle(1, 1.0, 0.45, 0.15);
  uncertain.run();
  EXPECT_TRUE(uncertain.walker.lastStep().detouring);
  EXPECT_LT(uncertain.walker.lastStep().direction.y(), 0.0);
}

TEST(PotentialFieldWalker, ApproachingObstacleIsAvoidedEarlier) {
  Harness still;
  still.target(3.0, 0.0);
  still.obstacle(1, 1.4, 0.5);
  still.run();
  EXPECT_FALSE(still.walker.lastStep().detouring);
  Harness approaching;
  approaching.target(3.0, 0.0);
  approaching.obstacle(1, 1.4, 0.5, 0.0, {-0.4, 0.0});
  approaching.run();
  EXPECT_TRUE(approaching.walker.lastStep().detouring);
}

TEST(PotentialFieldWalker, CrossingObstacleIsPassedBehind) {
  Harness h;
  h.target(4.0, 0.0);
  // Crosses the path from right to left: passing behind it means passing right.
  h.obstacle(3, 1.2, -0.3, 0.02, {0.0, 0.3});
  h.run();
  EXPECT_EQ(h.walker.navigator().committedSide(3), PassSide::right);
}

TEST(PotentialFieldWalker, TargetStraightBehindObstacleWithoutOscillation) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Harness h;
    h.target(3.0, 0.0);
    // Noisy measurements make left and right look better in turn; the side must hold.

    const LoopResult run = simulate(h, {{5, {1.5, 0.0}}}, 40.0, 0.05, 0.03, seed);
    EXPECT_TRUE(run.reached) << "seed " << seed;
    EXPECT_EQ(h.walker.navigator().sideChanges(), 0) << "seed " << seed;
    EXPECT_GT(run.min_centre_distance_m, 0.3) << "seed " << seed;
    // The path stays on one side of the obstacle's line while passing it.
    int sign = 0;
    for (const auto& q : run.path) {
      if (std::abs(q.y()) < 0.05 || q.x() < 0.5 || q.x() > 2.5) continue;
      const int s = q.y() > 0 ? 1 : -1;
      if (sign == 0) sign = s;
      EXPECT_EQ(s, sign) << "seed " << seed << " flipped at x=" << q.x();
      if (s != sign) break;
    }
    EXPECT_NE(sign, 0);
  }
}

/// Did the path cross the segment between the two obstacles (x = 1.5, |y| < half_gap)?
bool passedBetween(const LoopResult& run, double half_gap) {
  for (std::size_t i = 1; i < run.path.size(); ++i) {
    const auto& a = run.path[i - 1];
    const auto& b = run.path[i];
    if ((a.x() - 1.5) * (b.x() - 1.5) > 0 || a.x() == b.x()) continue;
    const double y = a.y() + (b.y() - a.y()) * (1.5 - a.x()) / (b.x() - a.x());
    if (std::abs(y) < half_gap) return true;
  }
  return false;
}

TEST(PotentialFieldWalker, NarrowGapIsPassedWhenWideEnough) {
  Harness h;
  h.target(3.5, 0.0);
  const auto& p = h.walker.parameters();
  // Free space between the footprints: robot width plus both margins plus 10 cm.
  const double free = 2 * (p.robot_radius_m + p.clearance_margin_m) + 0.10;
  const double half = 0.5 * free + p.obstacle_radius_m;
  const LoopResult run = simulate(h, {{1, {1.5, half}}, {2, {1.5, -half}}}, 40.0, 0.05);
  EXPECT_TRUE(run.reached);
  EXPECT_TRUE(passedBetween(run, half));
  EXPECT_GT(run.min_centre_distance_m, p.robot_radius_m + p.obstacle_radius_m);
}

TEST(PotentialFieldWalker, NarrowGapIsAvoidedWhenTooNarrow) {
  Harness h;
  h.target(3.5, 0.0);
  const auto& p = h.walker.parameters();
  // The robot would fit physically (2 cm to spare) but not with its margins.
  const double free = 2 * p.robot_radius_m + 0.02;
  const double half = 0.5 * free + p.obstacle_radius_m;
  const LoopResult run = simulate(h, {{1, {1.5, half}}, {2, {1.5, -half}}}, 60.0, 0.05);
  EXPECT_FALSE(passedBetween(run, half));
  EXPECT_TRUE(run.reached);  // goes around both
  EXPECT_GT(run.min_centre_distance_m, p.robot_radius_m + p.obstacle_radius_m);
}

TEST(PotentialFieldWalker, BacksOffInsideSafetyRadiusAndStopsWithoutBackOff) {
  Harness h;
  h.target(3.0, 0.0);
  h.obstacle(1, 0.25, 0.1);
  WalkRequest w = h.run();
  EXPECT_TRUE(h.walker.lastStep().safety_stop);
  EXPECT_LT(w.vx_mps, 0.0);  // away from the obstacle ahead-left
  EXPECT_LT(w.vy_mps, 0.0);
  EXPECT_EQ(w.omega_radps, 0.0);
  PotentialFieldParameters p = h.walker.parameters();
  p.back_off_mps = 0.0;
  h.walker.setParameters(p);
  w = h.run();
  EXPECT_TRUE(h.walker.lastStep().safety_stop);
  EXPECT_EQ(w.vx_mps, 0.0);
  EXPECT_EQ(w.vy_mps, 0.0);
  EXPECT_EQ(w.omega_radps, 0.0);
}

TEST(PotentialFieldWalker, BacksOffAsFastAsTheWalkGoesInThatDirectionWhenAskedTo) {
  Harness h;
  h.target(3.0, 0.0);
  h.obstacle(1, -0.25, 0.0);                // behind: the way out is forward
  EXPECT_NEAR(h.run().vx_mps, 0.15, 1e-9);  // back_off_mps
  PotentialFieldParameters p = h.walker.parameters();
  p.back_off_at_walk_limit = true;
  h.walker.setParameters(p);
  WalkRequest w = h.run();
  EXPECT_TRUE(h.walker.lastStep().safety_stop);
  EXPECT_NEAR(w.vx_mps, p.max_forward_mps, 1e-9);
  EXPECT_NEAR(w.vy_mps, 0.0, 1e-9);
  h.tracked.obstacles[0].position_m = {0.25, 0.0};  // ahead: backwards is no faster
  w = h.run();
  EXPECT_NEAR(w.vx_mps, -p.max_backward_mps, 1e-9);
  h.tracked.obstacles[0].position_m = {-0.18, -0.18};  // behind-right: forward-left, on the
  w = h.run();                                         // walk ellipse
  EXPECT_GT(w.vx_mps, 0.0);
  EXPECT_GT(w.vy_mps, 0.0);
  EXPECT_NEAR(
      std::pow(w.vx_mps / p.max_forward_mps, 2) + std::pow(w.vy_mps / p.max_sideways_mps, 2), 1.0,
      1e-9);
}

TEST(PotentialFieldWalker, BacksOffEarlierFromWhatMayMoveThanFromWhatStandsStill) {
  Harness h;
  h.target(3.0, 0.0);
  const auto& p = h.walker.parameters();
  ASSERT_GT(p.moving_safety_radius_m, p.safety_radius_m);
  const double between = 0.5 * (p.safety_radius_m + p.moving_safety_radius_m);
  h.obstacle(1, between, 0.0);  // standing still: outside the safety radius
  h.run();
  EXPECT_FALSE(h.walker.lastStep().safety_stop);
  h.tracked.obstacles.clear();
  h.obstacle(1, between, 0.0, 0.0, {0.0, 0.15});  // the same place, walking across
  const WalkRequest w = h.run();
  EXPECT_TRUE(h.walker.lastStep().safety_stop);
  EXPECT_LT(w.vx_mps, 0.0);  // away from it
  h.tracked.obstacles.clear();
  h.obstacle(1, between, 0.0, 0.0, {0.0, 0.0}, 0.05);  // no known velocity: it may walk
  h.run();
  EXPECT_TRUE(h.walker.lastStep().safety_stop);
}

TEST(PotentialFieldWalker, StandingRobotBacksOffFromAnIntruder) {
  Harness h;
  h.motion.mode = MotionRequest::Mode::stand;
  h.obstacle(1, 1.0, 0.0);
  EXPECT_EQ(h.run().vx_mps, 0.0);
  h.tracked.obstacles[0].position_m = {-0.2, 0.0};  // closing in from behind
  const WalkRequest w = h.run();
  EXPECT_TRUE(h.walker.lastStep().safety_stop);
  EXPECT_GT(w.vx_mps, 0.0);
}

TEST(PotentialFieldWalker, OutputRespectsWalkLimitsAndSpeedFraction) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    Harness h;
    h.target(u(rng), u(rng));
    h.motion.speed_fraction = 0.5;
    for (int k = 0; k < 3; ++k)
      h.obstacle(k, u(rng) * 0.5, u(rng) * 0.5, 0.05, {u(rng) * 0.1, u(rng) * 0.1});
    const WalkRequest w = h.run();
    ASSERT_LE(ellipsoid(w, h.walker.parameters()), 1.0 + 1e-9);
    if (!h.walker.lastStep().safety_stop) {
      const double ax = w.vx_mps >= 0 ? 0.25 : 0.15;
      ASSERT_LE(std::pow(w.vx_mps / ax, 2) + std::pow(w.vy_mps / 0.15, 2), 0.25 + 1e-9);
    }
  }
  Harness h;
  h.target(3.0, 0.0);
  h.motion.speed_fraction = 0.5;
  EXPECT_DOUBLE_EQ(h.run().vx_mps, 0.125);
}

TEST(PotentialFieldWalker, EscapesLocalMinimumOfWall) {
  // A U-shaped trap opening towards the robot: the field's minimum is inside it.
  Harness h;
  h.target(4.0, 0.0);
  std::vector<WorldObstacle> wall;
  int id = 0;
  for (double y = -1.0; y <= 1.01; y += 0.25) wall.push_back({id++, {2.0, y}});
  for (double x = 1.0; x < 2.0; x += 0.25) {
    wall.push_back({id++, {x, 1.0}});
    wall.push_back({id++, {x, -1.0}});
  }
  const LoopResult run = simulate(h, wall, 120.0, 0.1);
  EXPECT_TRUE(run.reached);
  EXPECT_GT(run.min_centre_distance_m, 0.3);
}

TEST(PotentialFieldWalker, TimeToContactOfConstantVelocities) {
  PredictedObstacle o{{2.0, 0.0}, {0.0, 0.0}, 0.5};
  EXPECT_NEAR(timeToContact(o, {0.5, 0.0}), 3.0, 1e-12);   // (2 - 0.5) / 0.5
  EXPECT_TRUE(std::isinf(timeToContact(o, {-0.1, 0.0})));  // moving apart
  EXPECT_TRUE(std::isinf(timeToContact(o, {0.0, 0.0})));   // both still
  o.velocity_mps = {-0.5, 0.0};                            // it comes at us
  EXPECT_NEAR(timeToContact(o, {0.0, 0.0}), 3.0, 1e-12);
  EXPECT_NEAR(timeToContact(o, {0.5, 0.0}), 1.5, 1e-12);
  o.position_m = {2.0, 0.6};  // passes beside us, outside the contact distance
  EXPECT_TRUE(std::isinf(timeToContact(o, {0.0, 0.0})));
  o.position_m = {0.3, 0.0};  // within the contact distance and closing: contact now
  EXPECT_EQ(timeToContact(o, {0.0, 0.0}), 0.0);
  EXPECT_TRUE(std::isinf(timeToContact(o, {-0.6, 0.0})));  // leaving faster than it comes
}

TEST(PotentialFieldWalker, TimeToContactWithUncertainVelocityGrowsTheContactDistance) {
  PredictedObstacle o{{2.0, 0.0}, {0.0, 0.0}, 0.5, 0.25};
  EXPECT_NEAR(timeToContact(o, {0.0, 0.0}), 6.0, 1e-12);  // (2 - 0.5) / 0.25: it may come
  EXPECT_NEAR(timeToContact(o, {0.5, 0.0}), 2.0, 1e-12);  // (2 - 0.5) / (0.5 + 0.25)
  // Walking away faster than it spreads: never; slower: it catches up.
  EXPECT_TRUE(std::isinf(timeToContact(o, {-0.3, 0.0})));
  EXPECT_NEAR(timeToContact(o, {-0.1, 0.0}), 10.0, 1e-12);  // (2 - 0.5) / (0.25 - 0.1)
  // Passing beside it at 1 m: the spread reaches the path after a while.
  o.position_m = {0.0, 1.0};
  o.velocity_mps = {-0.2, 0.0};
  const double t = timeToContact(o, {0.0, 0.0});
  ASSERT_TRUE(std::isfinite(t));
  EXPECT_NEAR(std::hypot(-0.2 * t, 1.0), 0.5 + 0.25 * t, 1e-9);
  o.growth_mps = 0.0;
  EXPECT_TRUE(std::isinf(timeToContact(o, {0.0, 0.0})));
}

TEST(PotentialFieldWalker, UncertainVelocityOfACrossingWalkerIsRespected) {
  // Walkers cross the robot's way at 0.2 m/s, but their tracks' velocities are as uncertain
  // as they are large (std 0.2 m/s), so the significant velocity is zero: the spread of where
  // they may be (vo_velocity_sigmas) keeps the wanted clearance margin, taking them as still
  // does not.
  auto worst = [](double sigmas) {
    double closest = 1e9;
    for (double x : {0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0}) {
      Harness h;
      PotentialFieldParameters p = h.walker.parameters();
      p.vo_velocity_sigmas = sigmas;
      h.walker.setParameters(p);
      h.target(4.0, 0.0);
      const LoopResult run = simulate(h, {{1, {x, 1.2}, {0.0, -0.2}, 0.2}}, 60.0, 0.05);
      EXPECT_TRUE(run.reached) << "walker at x=" << x;
      closest = std::min(closest, run.min_centre_distance_m);
    }
    return closest;
  };
  const PotentialFieldParameters p;
  const double wanted = p.robot_radius_m + p.obstacle_radius_m + p.clearance_margin_m;
  EXPECT_GT(worst(2.0), wanted);
  EXPECT_LT(worst(0.0), wanted);
}

TEST(PotentialFieldWalker, StandingRobotStepsOutOfAnApproachingWalkersPath) {
  // A walker comes at the standing robot from its left at 0.2 m/s; backing straight away
  // from it (right, at most 0.15 m/s sideways) cannot escape, leaving its path can.
  auto run = [](bool filter) {
    Harness h;
    h.motion.mode = MotionRequest::Mode::stand;
    h.target(20.0, 20.0);  // never reached: simulate() runs the whole time
    PotentialFieldParameters p = h.walker.parameters();
    p.velocity_filter = filter;
    h.walker.setParameters(p);
    return simulate(h, {{1, {0.0, 1.2}, {0.0, -0.2}}}, 12.0, 0.01);
  };
  const LoopResult filtered = run(true);
  EXPECT_GT(filtered.min_centre_distance_m, 0.30);  // footprints never touch
  // It left the walker's line (x = 0) forwards or backwards, not only sideways.
  EXPECT_GT(std::abs(filtered.path.back().x()), 0.3);
  EXPECT_LT(run(false).min_centre_distance_m, 0.30);  // the plain back-off is caught
}

/// Makes the harness's robot stand and turn on the spot at 1 rad/s (stand_turn_radps).
void standAndTurn(Harness& h) {
  h.motion.mode = MotionRequest::Mode::stand;
  PotentialFieldParameters p = h.walker.parameters();
  p.stand_turn_radps = 1.0;
  h.walker.setParameters(p);
}

/// Direction ages (36 sectors) all `age_s`, except `old_s` around `bearing_rad` (+-0.2 rad).
std::vector<double> directionAges(double age_s, double bearing_rad, double old_s) {
  std::vector<double> ages(36, age_s);
  for (int k = 0; k < 36; ++k) {
    const double centre = directionSectorCentre(k, 36);
    if (std::abs(normalizeAngle(centre - bearing_rad)) <= 0.2)
      ages[static_cast<std::size_t>(k)] = old_s;
  }
  return ages;
}

TEST(PotentialFieldWalker, StandingRobotTurnsTowardsWhereNobodyLookedForLong) {
  Harness h;
  standAndTurn(h);
  h.tracked.direction_unseen_s = directionAges(0.5, 2.0, 8.0);  // old on the left, behind
  WalkRequest w = h.run();
  EXPECT_EQ(w.vx_mps, 0.0);
  EXPECT_EQ(w.vy_mps, 0.0);
  EXPECT_GT(w.omega_radps, 0.5);
  h.tracked.direction_unseen_s = directionAges(0.5, -2.0, 8.0);  // ... on the right
  EXPECT_LT(h.run().omega_radps, -0.5);
  h.tracked.direction_unseen_s = directionAges(0.5, -2.0, 1.5);  // all looked at recently
  EXPECT_EQ(h.run().omega_radps, 0.0);
  h.tracked.direction_unseen_s.clear();  // nothing known about the directions: keep turning
  EXPECT_GT(h.run().omega_radps, 0.5);
}

TEST(PotentialFieldWalker, StandingRobotDoesNotTurnWhileBackingOffOrWhenTurningIsOff) {
  Harness h;
  standAndTurn(h);
  h.tracked.direction_unseen_s = directionAges(0.5, 2.0, 8.0);
  h.obstacle(1, 0.25, 0.0);  // an intruder inside the safety radius
  const WalkRequest w = h.run();
  EXPECT_TRUE(h.walker.lastStep().safety_stop);
  EXPECT_LT(w.vx_mps, 0.0);
  EXPECT_EQ(w.omega_radps, 0.0);
  Harness still;  // stand_turn_radps 0 (the code's default)
  still.motion.mode = MotionRequest::Mode::stand;
  still.tracked.direction_unseen_s = directionAges(0.5, 2.0, 8.0);
  EXPECT_EQ(still.run().omega_radps, 0.0);
}

TEST(PotentialFieldWalker, AWalkingRobotDoesNotTurnToLook) {
  Harness h;
  standAndTurn(h);
  h.motion.mode = MotionRequest::Mode::walk_to_target;
  h.target(2.0, 0.0);
  h.tracked.direction_unseen_s = directionAges(0.5, 2.0, 8.0);
  EXPECT_NEAR(h.run().omega_radps, 0.0, 1e-9);  // the target is straight ahead
}

TEST(PotentialFieldWalker, CrossingWalkersAreAvoidedInClosedLoop) {
  // Walkers cross the robot's way from the left at 0.2 m/s, timed to meet it at different
  // places; it passes each without contact and reaches its target.
  for (double x : {0.6, 1.0, 1.4, 1.8, 2.2}) {
    Harness h;
    h.target(4.0, 0.0);
    const LoopResult run = simulate(h, {{1, {x, 1.5}, {0.0, -0.2}}}, 60.0, 0.05);
    EXPECT_TRUE(run.reached) << "walker at x=" << x;
    EXPECT_GT(run.min_centre_distance_m, 0.30) << "walker at x=" << x;
  }
}

TEST(PotentialFieldWalker, BodyFacesNearTheTargetWhileDetouring) {
  Harness h;
  h.target(4.0, 0.0);
  const auto& p = h.walker.parameters();
  const LoopResult run = simulate(h, {{1, {1.5, 0.05}}}, 40.0, 0.05);
  ASSERT_TRUE(run.reached);
  double largest = 0.0;
  for (std::size_t i = 0; i < run.path.size(); ++i) {
    const Eigen::Vector2d to_target = Eigen::Vector2d(4.0, 0.0) - run.path[i];
    if (to_target.norm() < 0.3) break;
    const double error =
        std::abs(normalizeAngle(run.headings[i] - std::atan2(to_target.y(), to_target.x())));
    largest = std::max(largest, error);
  }
  EXPECT_GT(largest, 0.1);                             // it does turn towards the detour
  EXPECT_LE(largest, p.max_facing_offset_rad + 0.05);  // but not further than allowed
}

TEST(PotentialFieldWalker, CarpetEdgeIsAnObstacle) {
  // A target just beyond the carpet's edge (y = 3.7): the robot stays inside it.
  auto run = [](double half_y) {
    Harness h;
    h.field.barrier_half_y_m = half_y;
    h.pose.pose = {{0.0, 3.2}, 0.0};
    h.target(2.0, 3.75);
    const LoopResult r = simulate(h, {}, 20.0, 0.02);
    double highest = -1e9;
    for (const auto& q : r.path) highest = std::max(highest, q.y());
    return highest;
  };
  const double edge = 3.7;
  EXPECT_LT(run(edge), edge - Harness().walker.parameters().robot_radius_m);
  EXPECT_GT(run(0.0), edge - 0.05);  // without the edge it walks (nearly) onto it
}

TEST(PotentialFieldWalker, GoalPostsAndNetsAreObstacles) {
  // A target on the right goal's net side, straight past its post at (4.5, -0.75): with the
  // goals known the robot keeps off the post and the net; without them it walks through both.
  auto run = [](double goal_line_half_x) {
    Harness h;
    h.field.goal_line_half_x_m = goal_line_half_x;
    h.pose.pose = {{3.7, -0.75}, 0.0};
    h.target(4.75, -0.75);
    const LoopResult r = simulate(h, {}, 20.0, 0.02);
    double nearest_post = 1e9;
    double nearest_net = 1e9;  // to the net's side from the post to (5.0, -0.75)
    for (const auto& q : r.path) {
      nearest_post = std::min(nearest_post, (q - Eigen::Vector2d(4.5, -0.75)).norm());
      const Eigen::Vector2d on_net(std::clamp(q.x(), 4.5, 5.0), -0.75);
      nearest_net = std::min(nearest_net, (q - on_net).norm());
    }
    return std::pair{nearest_post, nearest_net};
  };
  const double radius = Harness().walker.parameters().robot_radius_m;
  const auto [with_post, with_net] = run(4.5);
  EXPECT_GT(with_post, radius + 0.05);  // + the post's radius
  EXPECT_GT(with_net, radius);
  const auto [without_post, without_net] = run(0.0);
  EXPECT_LT(without_post, radius + 0.05);
  EXPECT_LT(without_net, radius);
}

TEST(PotentialFieldWalker, DeterministicForSameInputs) {
  auto once = [] {
    Harness h;
    h.target(3.0, 0.0);
    return simulate(h, {{5, {1.5, 0.0}}}, 20.0, 0.05, 0.03, 9).path;
  };
  const auto a = once();
  const auto b = once();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
}

}  // namespace
}  // namespace cuefusion
