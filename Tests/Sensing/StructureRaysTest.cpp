// StructureRays: ray and cone distances to the barrier, the goal posts and the nets.
#include "Modules/Sensing/StructureEcho/StructureRays.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cuefusion {
namespace {

const KnownFieldStructure kSpl{};
constexpr double kFar = 20.0;

double ray(const Eigen::Vector2d& origin, double angle_rad, double range_m = kFar,
           const KnownFieldStructure& structure = kSpl) {
  return rayDistanceToStructure(structure, origin, {std::cos(angle_rad), std::sin(angle_rad)},
                                range_m);
}

TEST(StructureRays, RaysHitTheBarrierFromInside) {
  EXPECT_NEAR(ray({0.0, 0.0}, M_PI / 2), 3.7, 1e-12);
  EXPECT_NEAR(ray({1.0, -3.0}, -M_PI / 2), 0.7, 1e-12);
  // Obliquely: 1 m from the +y wall at 45 degrees.
  EXPECT_NEAR(ray({0.0, 2.7}, M_PI / 4), std::sqrt(2.0), 1e-12);
  // Along +x beside the goals (|y| > the goal's half width): the barrier at x = 5.2.
  EXPECT_NEAR(ray({3.0, 1.5}, 0.0), 2.2, 1e-12);
}

TEST(StructureRays, RaysHitThePostsAndTheNet) {
  // Straight at the +x goal's left post from its front: its surface, 0.05 m before the centre.
  EXPECT_NEAR(ray({3.5, 0.75}, 0.0), 1.0 - 0.05, 1e-12);
  // Into the goal mouth: the net's back at x = 5.0, not the barrier at 5.2.
  EXPECT_NEAR(ray({4.0, 0.0}, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(ray({-4.0, 0.2}, M_PI), 1.0, 1e-12);
  // Inside the goal, sideways: the net's side at y = -0.75.
  EXPECT_NEAR(ray({4.8, 0.0}, -M_PI / 2), 0.75, 1e-12);
  // From inside a post the structure is at distance 0.
  EXPECT_DOUBLE_EQ(ray({4.5, 0.75}, 1.0), 0.0);
}

TEST(StructureRays, NothingBeyondTheRangeOrSwitchedOff) {
  EXPECT_TRUE(std::isinf(ray({0.0, 0.0}, M_PI / 2, 1.5)));
  EXPECT_NEAR(ray({0.0, 2.5}, M_PI / 2, 1.5), 1.2, 1e-12);
  KnownFieldStructure none;
  none.barrier_half_x_m = 0.0;
  none.goal_line_half_x_m = 0.0;
  EXPECT_TRUE(std::isinf(ray({4.0, 0.0}, 0.0, kFar, none)));
  KnownFieldStructure posts_only = kSpl;
  posts_only.goal_depth_m = 0.0;
  posts_only.barrier_half_x_m = 0.0;
  EXPECT_TRUE(std::isinf(ray({4.0, 0.0}, 0.0, kFar, posts_only)));  // the open goal mouth
  EXPECT_NEAR(ray({4.0, 0.75}, 0.0, kFar, posts_only), 0.45, 1e-12);
}

TEST(StructureRays, TheConeFindsTheNearestStructureAcrossItsWidth) {
  // Facing along the +y wall 0.3 m from it: the axis sees the far barrier, the cone's left
  // edge (30 degrees) the near wall at 0.3 / sin(30 deg) = 0.6 m.
  const double cone = coneDistanceToStructure(kSpl, {0.0, 3.4}, 0.0, M_PI / 6, 31, kFar);
  EXPECT_NEAR(cone, 0.6, 1e-9);
  EXPECT_NEAR(coneDistanceToStructure(kSpl, {0.0, 3.4}, 0.0, M_PI / 6, 1, kFar), 5.2, 1e-12);
  EXPECT_TRUE(std::isinf(coneDistanceToStructure(kSpl, {0.0, 0.0}, 0.0, M_PI / 6, 31, 1.5)));
}

}  // namespace
}  // namespace cuefusion
