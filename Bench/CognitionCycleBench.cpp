// One robot's whole cognition cycle (every module of the crossing configuration: camera matrix,
// ColorMap, MSER-SIFT on the full 640x480 frame, sonar, ObstacleModel, behaviour, potential
// field) against OpenCV's full SIFT (DoG detector + descriptors) on the same frame, both
// single-threaded in this process. The paper could afford VM once a second; the ratio says
// whether we can afford it every frame. Also what a cycle log adds to a cycle: the frame's
// inputs made into a message and encoded, with the image raw (process boundary) and as PNG (logs).
#include <benchmark/benchmark.h>

#include <fstream>
#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "Framework/Cognition.h"
#include "Framework/ConfigPaths.h"
#include "Messages/Converters.h"
#include "Sim2D/Scenario/ScenarioLoader.h"
#include "Sim2D/Simulator.h"

namespace cuefusion {
namespace {

/// Robot 0's sensor inputs of one crossing cycle with obstacles in view, and where its config is.
struct CapturedCycle {
  cuefusion_msgs::FrameInputs inputs;
  ConfigPaths paths;
};

CapturedCycle captureCrossingCycle() {
  const auto root = defaultConfigRoot();
  const sim2d::ScenarioLocation location = sim2d::resolveScenario(root, "crossing");
  sim2d::ScenarioSettings settings = sim2d::loadScenarioFile(location.file);
  const std::string robot_name = settings.robots.front().name;
  sim2d::SimulatorOptions options;
  options.config_root = root;
  options.config_scenario = location.config_scenario;
  options.camera = true;
  options.duration_s = 1e9;
  sim2d::Simulator sim(std::move(settings), options);
  for (int cycle = 0; cycle < 45; ++cycle) sim.runCycle();  // 1.5 s: walkers in view
  CapturedCycle captured{makeFrameInputs(0, sim.cognition(0)->blackboard()),
                         ConfigPaths{root, location.config_scenario, robot_name}};
  return captured;
}

double residentMegabytes(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field, 0) == 0) return std::stod(line.substr(line.find(':') + 1)) / 1024.0;
  }
  return 0.0;
}

void BM_CognitionCycleMserSiftEveryFrame(benchmark::State& state) {
  const CapturedCycle captured = captureCrossingCycle();
  Cognition cognition(captured.paths, 0);
  cuefusion_msgs::FrameInputs inputs = captured.inputs;
  for (auto _ : state) {
    ++inputs.cycle;
    inputs.time_s += sim2d::Simulator::kCycle_s;
    inputs.image_time_s = inputs.time_s;
    applyFrameInputs(inputs, cognition.blackboard());
    cognition.runCycle();
  }
  for (const ModuleTiming& timing : cognition.timing()) {
    if (timing.meanMs() >= 0.05) state.counters[timing.module + "_ms"] = timing.meanMs();
  }
  state.counters["rss_MB"] = residentMegabytes("VmRSS");
  state.counters["peak_rss_MB"] = residentMegabytes("VmHWM");
}
BENCHMARK(BM_CognitionCycleMserSiftEveryFrame)->Unit(benchmark::kMillisecond)->MinTime(5.0);

void BM_OpenCvFullSiftSameFrame(benchmark::State& state) {
  const CapturedCycle captured = captureCrossingCycle();
  const cuefusion_msgs::FrameInputs& inputs = captured.inputs;
  const cv::Mat bgr(inputs.image_height, inputs.image_width, CV_8UC3,
                    const_cast<std::uint8_t*>(inputs.image_data.data()));
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  const cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  for (auto _ : state) {
    sift->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
    benchmark::DoNotOptimize(descriptors.data);
  }
  state.counters["keypoints"] = static_cast<double>(keypoints.size());
}
BENCHMARK(BM_OpenCvFullSiftSameFrame)->Unit(benchmark::kMillisecond)->MinTime(5.0);

/// Robot 0's inputs made into FrameInputs (image raw or PNG) and encoded, as a log writes them.
void encodeInputs(benchmark::State& state, ImageFormat format) {
  const CapturedCycle captured = captureCrossingCycle();
  Blackboard blackboard;
  applyFrameInputs(captured.inputs, blackboard);
  std::vector<char> bytes;
  for (auto _ : state) {
    const cuefusion_msgs::FrameInputs message = makeFrameInputs(0, blackboard, format);
    bytes.resize(static_cast<std::size_t>(message.getEncodedSize()));
    message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    benchmark::DoNotOptimize(bytes.data());
  }
  state.counters["message_MB"] = static_cast<double>(bytes.size()) / (1024.0 * 1024.0);
}

void BM_CycleLogInputsRawImage(benchmark::State& state) { encodeInputs(state, ImageFormat::raw); }
BENCHMARK(BM_CycleLogInputsRawImage)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_CycleLogInputsPngImage(benchmark::State& state) { encodeInputs(state, ImageFormat::png); }
BENCHMARK(BM_CycleLogInputsPngImage)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace cuefusion

int main(int argc, char** argv) {
  cv::setNumThreads(0);  // single-threaded, as on the robot's one usable core
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
