// One robot's cognition with its learned models (the crossing configuration: ColorMap, the
// MSER-SIFT databases, error models, ...) must fit in 200 MB resident. The whole test process
// (gtest, the simulator that renders robot 0's frames, and robot 0's cognition) is held to it,
// which bounds the cognition alone from above.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "Framework/Cognition.h"
#include "Framework/ConfigPaths.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion {
namespace {

/// A field of /proc/self/status in MiB (the kernel prints kB).
double statusMegabytes(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1)) / 1024.0;
  }
  ADD_FAILURE() << "no " << field << " in /proc/self/status";
  return 0.0;
}

TEST(Resources, OneRobotCognitionWithLearnedModelsStaysUnder200MB) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine inflate the resident size";
#endif
  const auto root = defaultConfigRoot();
  const sim2d::ScenarioLocation location = sim2d::resolveScenario(root, "crossing");
  sim2d::SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  options.camera = true;
  sim2d::Simulator sim(sim2d::loadScenarioFile(location.file), options);
  ASSERT_TRUE(sim.scenario().robots.front().cognition);
  for (int cycle = 0; cycle < 30; ++cycle) sim.runCycle();  // robot 0: the whole pipeline
  const Cognition* cognition = sim.cognition(0);
  ASSERT_NE(cognition, nullptr);
  for (const auto& robot : sim.scenario().robots) {
    if (robot.id != 0) {
      EXPECT_EQ(sim.cognition(robot.id), nullptr) << "one cognition only";
    }
  }
  const double peak_mb = statusMegabytes("VmHWM");
  RecordProperty("peak_rss_MB", std::to_string(peak_mb));
  EXPECT_LT(peak_mb, 200.0);
}

}  // namespace
}  // namespace cuefusion
