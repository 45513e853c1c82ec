#include "Apps/Common/PersistentError.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cuefusion::app {
namespace {

TEST(PersistentErrorTest, SeparatesEachTrialsBiasFromItsScatter) {
  // Trial biases +0.2 (4 frames) and -0.1 (2 frames); scatter +-0.05 and +-0.3 about them.
  const PersistentError split = splitPersistentError({{0.25, 0.15, 0.25, 0.15}, {-0.4, 0.2}});
  EXPECT_EQ(split.groups, 2U);
  EXPECT_EQ(split.samples, 6U);
  // Weighted by frames: (4 * 0.04 + 2 * 0.01) / 6 = 0.03.
  EXPECT_NEAR(split.between_rms, std::sqrt(0.03), 1e-12);
  EXPECT_NEAR(split.mean_abs_bias, (4 * 0.2 + 2 * 0.1) / 6.0, 1e-12);
  // (4 * 0.0025 + 2 * 0.09) / 6.
  EXPECT_NEAR(split.within_rms, std::sqrt((4 * 0.0025 + 2 * 0.09) / 6.0), 1e-12);
}

TEST(PersistentErrorTest, AConstantErrorPerTrialHasNoScatter) {
  const PersistentError split = splitPersistentError({{0.3, 0.3}, {-0.3}});
  EXPECT_NEAR(split.between_rms, 0.3, 1e-12);
  EXPECT_NEAR(split.mean_abs_bias, 0.3, 1e-12);
  EXPECT_NEAR(split.within_rms, 0.0, 1e-12);
}

TEST(PersistentErrorTest, ScatterAroundZeroHasNoBias) {
  const PersistentError split = splitPersistentError({{0.1, -0.1}, {0.2, -0.2}});
  EXPECT_NEAR(split.between_rms, 0.0, 1e-12);
  EXPECT_NEAR(split.within_rms, std::sqrt((0.02 + 0.08) / 4.0), 1e-12);
}

TEST(PersistentErrorTest, EmptyTrialsAreSkippedAndNothingGivesZero) {
  const PersistentError none = splitPersistentError({});
  EXPECT_EQ(none.samples, 0U);
  EXPECT_DOUBLE_EQ(none.between_rms, 0.0);
  const PersistentError skipped = splitPersistentError({{}, {0.5}, {}});
  EXPECT_EQ(skipped.groups, 1U);
  EXPECT_NEAR(skipped.between_rms, 0.5, 1e-12);
}

}  // namespace
}  // namespace cuefusion::app
