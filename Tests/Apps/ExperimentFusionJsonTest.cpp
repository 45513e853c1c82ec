// experiment h2 and experiment table5 --json, end to end through the executable: the documents
// issue 5 specifies (every statistic {"mean", "std"}), on PerceptOracle percepts (fast).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "Tests/Support/RunCuefusion.h"

namespace cuefusion::app {
namespace {

const std::string kConfig = std::string(CUEFUSION_SOURCE_DIR) + "/Config";

nlohmann::json run(const std::string& arguments) {
  const auto [status, output] = test::runCuefusion(arguments + " --config " + kConfig +
                                                   " --scenario fusion-oracle --json 2>/dev/null");
  EXPECT_EQ(status, 0) << output;
  return nlohmann::json::parse(output, nullptr, false);
}

void expectStat(const nlohmann::json& j, const std::string& name) {
  ASSERT_TRUE(j.is_object()) << name << ": " << j.dump();
  ASSERT_TRUE(j.contains("mean") && j.contains("std")) << name << ": " << j.dump();
  EXPECT_GE(j["mean"].get<double>(), 0.0) << name;
  EXPECT_GE(j["std"].get<double>(), 0.0) << name;
}

TEST(ExperimentH2, JsonHasTheErrorsWithoutAndWithTemporalCues) {
  const nlohmann::json h2 = run("experiment h2 --trials 3 --seed 1");
  ASSERT_FALSE(h2.is_discarded());
  expectStat(h2["without_cm"], "without_cm");
  expectStat(h2["with_cm"], "with_cm");
  expectStat(h2["kalman_without_cues_cm"], "kalman_without_cues_cm");
  expectStat(h2["with_truth_cleaned_vm_cm"], "with_truth_cleaned_vm_cm");
  EXPECT_GT(h2["truth_cleaned_scored_frames"].get<int>(), 0);
  expectStat(h2["known_motion_average_cm"], "known_motion_average_cm");
  EXPECT_LE(h2["truth_cleaned_scored_frames"].get<int>(), h2["scored_frames"].get<int>());
  EXPECT_EQ(h2["trials"].get<int>(), 3);
  EXPECT_DOUBLE_EQ(h2["duration_s"].get<double>(), 4.0);
  EXPECT_GT(h2["scored_frames"].get<int>(), 0);
}

TEST(ExperimentH2, JsonSplitsEachErrorIntoTheTrialsBiasAndItsScatter) {
  const nlohmann::json h2 = run("experiment h2 --trials 3 --seed 1");
  ASSERT_FALSE(h2.is_discarded());
  for (const char* what : {"bias_corrected_measurement", "with"}) {
    const nlohmann::json& split = h2["persistent"][what];
    ASSERT_TRUE(split.is_object()) << what << ": " << h2.dump();
    const double rms = split["trial_bias_rms_cm"].get<double>();
    const double mean_abs = split["trial_bias_mean_abs_cm"].get<double>();
    // A mean of magnitudes never exceeds their rms; both are 0 only without any bias.
    EXPECT_GT(mean_abs, 0.0) << what;
    EXPECT_LE(mean_abs, rms + 1e-9) << what;
    EXPECT_GT(split["within_trial_rms_cm"].get<double>(), 0.0) << what;
  }
}

TEST(ExperimentH2, BearingsAloneAreTriangulatedOnlyForAStillObstacle) {
  const nlohmann::json moving = run("experiment h2 --trials 3 --seed 1");
  ASSERT_FALSE(moving.is_discarded());
  EXPECT_TRUE(moving["bearing_only_cm"].is_null()) << moving.dump();
  const nlohmann::json still = run("experiment h2 --trials 3 --seed 1 --obstacle-speed 0");
  ASSERT_FALSE(still.is_discarded());
  expectStat(still["bearing_only_cm"], "bearing_only_cm");
}

TEST(ExperimentH2, ALongerWalkScoresMoreFramesOfTheSameTrials) {
  const nlohmann::json four = run("experiment h2 --trials 3 --seed 1");
  const nlohmann::json eight = run("experiment h2 --trials 3 --seed 1 --duration-s 8");
  EXPECT_DOUBLE_EQ(eight["duration_s"].get<double>(), 8.0);
  EXPECT_GT(eight["scored_frames"].get<int>(), four["scored_frames"].get<int>());
}

TEST(ExperimentH2, ADurationOutsideTheRigIsAUsageError) {
  for (const char* bad : {"1", "25", "nan"}) {
    const auto [status, output] =
        test::runCuefusion("experiment h2 --trials 1 --duration-s " + std::string(bad) + " 2>&1");
    EXPECT_EQ(status, 2) << bad << ": " << output;
    EXPECT_NE(output.find("--duration-s"), std::string::npos) << output;
  }
}

TEST(ExperimentTable5, JsonHasEverySchemeWithDistanceBearingAndAccuracy) {
  const nlohmann::json t5 = run("experiment table5 --trials 1 --positions 3 --seed 1");
  ASSERT_FALSE(t5.is_discarded());
  for (const char* scheme : {"us", "vc", "vm", "fused"}) {
    const auto& s = t5["schemes"][scheme];
    expectStat(s["distance_cm"], std::string(scheme) + ".distance_cm");
    const double accuracy = s["accuracy"].get<double>();
    EXPECT_GE(accuracy, 0.0) << scheme;
    EXPECT_LE(accuracy, 1.0) << scheme;
    if (std::string(scheme) == "us")
      EXPECT_TRUE(s["bearing_deg"].is_null());  // the sonar has no bearing, only a side
    else
      expectStat(s["bearing_deg"], std::string(scheme) + ".bearing_deg");
  }
}

}  // namespace
}  // namespace cuefusion::app
