// experiment navigation --jobs: trials on several threads print the same bytes as on one.
#include <gtest/gtest.h>

#include <string>

#include "Tests/Support/RunCuefusion.h"

namespace cuefusion::app {
namespace {

/// stdout (JSON) and stderr (one line per trial) of six fused and sonar trials.
std::string output(int jobs) {
  const auto [status, text] = test::runCuefusion(
      "experiment navigation --config " + std::string(CUEFUSION_SOURCE_DIR) +
      "/Config --trials 6 --seed 101 --policies sonar,fused --json --per-trial --stand-at-goal "
      "--jobs " +
      std::to_string(jobs) + " 2>&1");
  EXPECT_EQ(status, 0) << text;
  return text;
}

TEST(NavigationJobs, ThreadsDoNotChangeTheOutput) {
  const std::string one = output(1);
  EXPECT_NE(one.find("seed 106"), std::string::npos) << one;
  EXPECT_EQ(output(3), one);
}

TEST(NavigationJobs, TraceNeedsOneThreadAndJobsMustBePositive) {
  const auto [trace_status, trace] =
      test::runCuefusion("experiment navigation --trials 2 --policies fused --trace --jobs 2 2>&1");
  EXPECT_NE(trace_status, 0);
  EXPECT_NE(trace.find("--trace"), std::string::npos) << trace;
  const auto [zero_status, zero] =
      test::runCuefusion("experiment navigation --trials 2 --jobs 0 2>&1");
  EXPECT_NE(zero_status, 0);
  EXPECT_NE(zero.find("--jobs must be >= 1"), std::string::npos) << zero;
}

}  // namespace
}  // namespace cuefusion::app
