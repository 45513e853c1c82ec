// Sim2D speed as real-time factors (simulated seconds per wall second, measured in this
// process): the ten-robot match with sonar and every robot's cognition (PerceptOracle,
// SonarModel) without cameras, and with all ten cameras rendered at 30 Hz.
#include <benchmark/benchmark.h>

#include "Framework/ConfigPaths.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::sim2d {
namespace {

Simulator makeMatch(bool camera, int width_px = 640, int height_px = 480) {
  const auto root = defaultConfigRoot();
  const ScenarioLocation location = resolveScenario(root, "match");
  ScenarioSettings settings = loadScenarioFile(location.file);
  settings.camera.width_px = width_px;
  settings.camera.height_px = height_px;
  SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  options.camera = camera;
  options.duration_s = 1e9;  // the benchmark decides how long it runs
  return Simulator(std::move(settings), options);
}

void report(benchmark::State& state) {
  const double cycles = static_cast<double>(state.iterations());
  state.counters["realtime_factor"] =
      benchmark::Counter(cycles * Simulator::kCycle_s, benchmark::Counter::kIsRate);
  state.counters["physics_steps_per_s"] =
      benchmark::Counter(cycles * Simulator::kStepsPerCycle, benchmark::Counter::kIsRate);
}

void BM_MatchTenRobotsNoCamera(benchmark::State& state) {
  Simulator sim = makeMatch(false);
  for (auto _ : state) sim.runCycle();
  report(state);
}
BENCHMARK(BM_MatchTenRobotsNoCamera)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

void BM_MatchTenCameras640(benchmark::State& state) {
  Simulator sim = makeMatch(true);
  for (auto _ : state) sim.runCycle();
  report(state);
}
BENCHMARK(BM_MatchTenCameras640)->Unit(benchmark::kMillisecond)->MinTime(5.0);

void BM_MatchTenCameras320(benchmark::State& state) {
  Simulator sim = makeMatch(true, 320, 240);
  for (auto _ : state) sim.runCycle();
  report(state);
}
BENCHMARK(BM_MatchTenCameras320)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
}  // namespace cuefusion::sim2d

BENCHMARK_MAIN();
