// Camera renderer speed: ms per frame of the ten-robot match scene at 640x480 and 320x240,
// with and without masks; the ground-truth extraction is always included. The frame/s of a
// whole match (ten cameras at 30 Hz) follows as 300 / (frames per second) of wall time per
// simulated second. `--write-examples DIR` writes the example frames shown in the docs.
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "Sim2D/Camera/CameraRenderer.h"
#include "Sim2D/Camera/DemoScenes.h"

namespace cuefusion::sim2d {
namespace {

void renderFrames(benchmark::State& state, int width, int height, bool masks) {
  const RenderScene scene = demoMatchScene(7);
  CameraRenderer renderer(scene);
  std::uint64_t seed = 0;
  std::size_t visible = 0;
  for (auto _ : state) {
    // Cycle through the ten robots' views as a match does.
    const int robot = static_cast<int>(seed % 10);
    const CameraView view =
        demoView(scene, robot, 0.3 * std::sin(0.7 * static_cast<double>(seed)), 0.3, width, height);
    RenderedFrame frame = renderer.render(scene, view, masks, seed++);
    visible += frame.visible.size();
    benchmark::DoNotOptimize(frame.bgr.data);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["visible_per_frame"] =
      static_cast<double>(visible) /
      static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
}

void BM_Render640(benchmark::State& s) { renderFrames(s, 640, 480, false); }
void BM_Render640Masks(benchmark::State& s) { renderFrames(s, 640, 480, true); }
void BM_Render320(benchmark::State& s) { renderFrames(s, 320, 240, false); }
void BM_Render320Masks(benchmark::State& s) { renderFrames(s, 320, 240, true); }
BENCHMARK(BM_Render640)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render640Masks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render320)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render320Masks)->Unit(benchmark::kMillisecond);

// Baseline in the same process: a 5x5 Gaussian blur of a 640x480 colour frame, so that the
// render times can be read as ratios on a machine whose load changes between runs.
void BM_BaselineBlur640(benchmark::State& state) {
  const RenderScene scene = demoMatchScene(7);
  CameraRenderer renderer(scene);
  const cv::Mat frame = renderer.render(scene, demoView(scene, 0, 0.0, 0.12), false, 1).bgr;
  cv::Mat out;
  for (auto _ : state) {
    cv::GaussianBlur(frame, out, cv::Size(5, 5), 0.0);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_BaselineBlur640)->Unit(benchmark::kMillisecond);

void BM_BuildSurroundings(benchmark::State& state) {
  const RenderScene scene = demoMatchScene(7);
  for (auto _ : state) {
    CameraRenderer renderer(scene);
    benchmark::DoNotOptimize(&renderer);
  }
}
BENCHMARK(BM_BuildSurroundings)->Unit(benchmark::kMillisecond);

/// The class mask in readable colours (unknown black, field green, lines white, ball orange,
/// robot body light grey, red, blue, goal yellow, background dark grey).
cv::Mat classMaskPicture(const cv::Mat& class_mask) {
  const cv::Vec3b palette[] = {{0, 0, 0},     {40, 150, 40},   {255, 255, 255},
                               {0, 128, 255}, {200, 200, 200}, {0, 0, 230},
                               {230, 60, 0},  {0, 220, 255},   {70, 70, 70}};
  cv::Mat picture(class_mask.size(), CV_8UC3);
  for (int r = 0; r < class_mask.rows; ++r) {
    for (int c = 0; c < class_mask.cols; ++c) {
      picture.at<cv::Vec3b>(r, c) = palette[std::min<int>(class_mask.at<std::uint8_t>(r, c), 8)];
    }
  }
  return picture;
}

int writeExamples(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const RenderScene match = demoMatchScene(7);
  CameraRenderer renderer(match);
  struct Shot {
    const char* name;
    int robot;
    double yaw, pitch;
  };
  for (const Shot& shot :
       {Shot{"camera_match", 0, 0.0, 0.12}, Shot{"camera_match_left", 0, 0.6, 0.1},
        Shot{"camera_match_up", 3, -1.2, -0.1}}) {
    const RenderedFrame f =
        renderer.render(match, demoView(match, shot.robot, shot.yaw, shot.pitch), true, 1);
    cv::imwrite((dir / (std::string(shot.name) + ".png")).string(), f.bgr);
    cv::imwrite((dir / (std::string(shot.name) + "_classes.png")).string(),
                classMaskPicture(f.class_mask));
    std::cout << shot.name << ": " << f.visible.size() << " visible obstacles\n";
  }
  const RenderScene office = demoOfficeScene(3);
  CameraRenderer office_renderer(office);
  const RenderedFrame f = office_renderer.render(office, demoView(office, 0, 0.0, 0.05), true, 1);
  cv::imwrite((dir / "camera_office.png").string(), f.bgr);
  const RenderedFrame small =
      renderer.render(match, demoView(match, 0, 0.0, 0.12, 320, 240), false, 1);
  cv::imwrite((dir / "camera_match_320.png").string(), small.bgr);
  return 0;
}

}  // namespace
}  // namespace cuefusion::sim2d

int main(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--write-examples") == 0) {
      return cuefusion::sim2d::writeExamples(argv[i + 1]);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
