// experiment camera-rates: what counts as a robot in view and as found, the visible / hidden
// split, merging, the scene it measures (crossing-dense's, rendered) and the command end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "Apps/Common/CameraDetectionRates.h"
#include "Framework/Parameters.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Tests/Support/ImageObstacles.h"
#include "Tests/Support/RunCuefusion.h"
#include "Tests/Support/TruthObstacles.h"

namespace cuefusion::app {
namespace {

using test::imageObstacleAt;
using test::truthRobotAt;

TEST(CameraDetectionRates, ARobotInViewIsFoundByAPerceptNearItInBearingAndDistance) {
  CameraRateTally tally({0.5, 1.0, 2.0}, {});
  GroundTruth truth;
  truth.valid = true;
  truth.obstacles = {truthRobotAt(1, 1.5, 0.1),
                     truthRobotAt(2, 0.7, 1.0)};  // robot 2: outside the view
  // VC 10 % short and 0.05 rad off: found; VM 40 % short: not this robot.
  tally.add(truth, 0.0, {imageObstacleAt(1.35, 0.15)}, {imageObstacleAt(0.9, 0.1)});
  const CameraRateCell& far = tally.cell(1, false);
  EXPECT_EQ(far.robots, 1);
  EXPECT_EQ(far.detected[0], 1);
  EXPECT_EQ(far.detected[1], 0);
  EXPECT_NEAR(far.relative_error_sum[0], 0.1, 1e-12);
  EXPECT_EQ(tally.cell(0, false).robots, 0);
  EXPECT_EQ(tally.cycles(), 1);
  EXPECT_EQ(tally.unmatchedPercepts(0), 0);
  EXPECT_EQ(tally.unmatchedPercepts(1), 1);  // VM's percept matched no robot: a phantom
  // Turning the head to robot 2 brings it into view; a percept 0.2 rad off does not count.
  tally.add(truth, 1.0, {}, {imageObstacleAt(0.7, 1.2)});
  EXPECT_EQ(tally.cell(0, false).robots, 1);
  EXPECT_EQ(tally.cell(0, false).detected[1], 0);
  // Near robots keep a 0.2 m distance gate: 0.55 m for a robot 0.7 m away is found.
  tally.add(truth, 1.0, {}, {imageObstacleAt(0.55, 1.0)});
  EXPECT_EQ(tally.cell(0, false).detected[1], 1);
}

TEST(CameraDetectionRates, ARobotBehindANearerOneIsCountedAsHidden) {
  CameraRateTally tally({0.5, 1.5, 3.0}, {});
  GroundTruth truth;
  truth.valid = true;
  truth.obstacles = {truthRobotAt(1, 1.0, 0.0), truthRobotAt(2, 2.0, 0.05)};
  GroundTruthObstacle box = truthRobotAt(3, 2.5, -0.3);
  box.is_robot = false;  // boxes are not robots to be found
  truth.obstacles.push_back(box);
  tally.add(truth, 0.0, {imageObstacleAt(2.1, 0.05)}, {});
  EXPECT_EQ(tally.cell(0, false).robots, 1);
  EXPECT_EQ(tally.cell(1, true).robots, 1);
  EXPECT_EQ(tally.cell(1, true).detected[0], 1);
  EXPECT_EQ(tally.cell(1, false).robots, 0);
  truth.valid = false;  // no truth this cycle: nothing counted
  tally.add(truth, 0.0, {}, {});
  EXPECT_EQ(tally.cell(0, false).robots, 1);
}

TEST(CameraDetectionRates, TalliesMergeBinByBinAndBinsMustAscend) {
  CameraRateTally a({0.5, 1.0, 2.0}, {});
  CameraRateTally b({0.5, 1.0, 2.0}, {});
  GroundTruth truth;
  truth.valid = true;
  truth.obstacles = {truthRobotAt(1, 1.5, 0.0)};
  a.add(truth, 0.0, {imageObstacleAt(1.5, 0.0)}, {});
  b.add(truth, 0.0, {}, {imageObstacleAt(1.5, 0.0)});
  a.merge(b);
  EXPECT_EQ(a.cell(1, false).robots, 2);
  EXPECT_EQ(a.cell(1, false).detected[0], 1);
  EXPECT_EQ(a.cell(1, false).detected[1], 1);
  EXPECT_THROW(a.merge(CameraRateTally({0.5, 2.0}, {})), std::invalid_argument);
  EXPECT_THROW(CameraRateTally({1.0, 0.5}, {}), std::invalid_argument);
  EXPECT_THROW(CameraRateTally({1.0}, {}), std::invalid_argument);
}

TEST(CameraDetectionRates, TheRenderedSceneIsCrossingDenseWithItsCameraOn) {
  const std::string root = std::string(CUEFUSION_SOURCE_DIR) + "/Config/Scenarios/";
  sim2d::ScenarioSettings dense = sim2d::loadScenarioFile(root + "crossing-dense/scenario.yaml");
  sim2d::ScenarioSettings rendered =
      sim2d::loadScenarioFile(root + "crossing-dense-rendered/scenario.yaml");
  EXPECT_FALSE(dense.camera.enabled);
  EXPECT_TRUE(rendered.camera.enabled);
  rendered.name = dense.name;
  rendered.description = dense.description;
  rendered.camera.enabled = false;
  EXPECT_EQ(ParameterWriter::toYaml(rendered), ParameterWriter::toYaml(dense));
}

TEST(CameraDetectionRates, TheCommandPrintsRatesInRangeAndKnotsAscending) {
  const auto [status, text] =
      test::runCuefusion("experiment camera-rates --config " + std::string(CUEFUSION_SOURCE_DIR) +
                         "/Config --runs 1 --duration 3 --min-robots 5 --json");
  ASSERT_EQ(status, 0) << text;
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["bins"].size(), 16u);
  long robot_frames = 0;
  for (const auto& bin : j["bins"])
    for (const char* side : {"visible", "hidden"}) {
      robot_frames += bin[side]["robot_frames"].get<long>();
      for (const char* key : {"vc_rate", "vm_rate"}) {
        EXPECT_GE(bin[side][key].get<double>(), 0.0);
        EXPECT_LE(bin[side][key].get<double>(), 1.0);
      }
    }
  EXPECT_GT(robot_frames, 0);
  EXPECT_EQ(j["cycles"].get<long>(), 90);  // 3 s of 30 Hz cycles
  EXPECT_GE(j["unmatched_per_cycle"]["feature"].get<double>(), 0.0);
  for (const char* scheme : {"color", "feature"}) {
    const auto& knots = j["detection_rate_by_distance"][scheme];
    ASSERT_FALSE(knots.empty()) << scheme;
    for (std::size_t i = 1; i < knots.size(); ++i)
      EXPECT_GT(knots[i][0].get<double>(), knots[i - 1][0].get<double>());
  }
  const auto [bad_status, bad] = test::runCuefusion("experiment camera-rates --runs 0 2>&1");
  EXPECT_NE(bad_status, 0);
  EXPECT_NE(bad.find("--runs must be >= 1"), std::string::npos) << bad;
}

}  // namespace
}  // namespace cuefusion::app
