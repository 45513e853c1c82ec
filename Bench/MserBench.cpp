// Own linear-time MSER (moments in the component tree) against cv::MSER on the same grey
// 640x480 images, single-threaded, same parameters; BM_Compare* time both on every image in
// one benchmark and report opencv_ms / own_ms. Two image kinds: rendered Sim2D frames (flat
// surfaces with carpet noise) and blob images (many nested regions, like natural photos).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "Modules/Perception/Features/Mser.h"
#include "Sim2D/Camera/CameraRenderer.h"
#include "Sim2D/Camera/DemoScenes.h"

namespace cuefusion::features {
namespace {

/// CPU time of this thread in ms: on this shared 2-core machine wall time includes waiting
/// for a core, thread CPU time does not.
double threadMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

std::vector<cv::Mat> renderedFrames() {
  std::vector<cv::Mat> out;
  const sim2d::RenderScene scene = sim2d::demoMatchScene(7);
  sim2d::CameraRenderer renderer(scene);
  for (int i = 0; i < 8; ++i) {
    auto frame =
        renderer.render(scene, sim2d::demoView(scene, i % 10, 0.4 * std::sin(0.9 * i), 0.3), false,
                        static_cast<std::uint64_t>(i));
    cv::Mat grey;
    cv::cvtColor(frame.bgr, grey, cv::COLOR_BGR2GRAY);
    out.push_back(grey);
  }
  return out;
}

std::vector<cv::Mat> blobImages() {
  std::vector<cv::Mat> out;
  for (int s = 0; s < 8; ++s) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(s));
    cv::Mat image(480, 640, CV_8UC1);
    cv::setRNGSeed(s);
    cv::randn(image, 120, 30);
    cv::GaussianBlur(image, image, cv::Size(0, 0), 3);
    for (int i = 0; i < 80; ++i)
      cv::ellipse(image, cv::Point(static_cast<int>(rng() % 640), static_cast<int>(rng() % 480)),
                  cv::Size(5 + static_cast<int>(rng() % 40), 5 + static_cast<int>(rng() % 30)),
                  static_cast<double>(rng() % 180), 0, 360,
                  cv::Scalar(static_cast<double>(rng() % 256)), -1);
    cv::GaussianBlur(image, image, cv::Size(0, 0), 1);
    out.push_back(image);
  }
  return out;
}

void compare(benchmark::State& state, const std::vector<cv::Mat>& images) {
  cv::setNumThreads(1);
  MserParameters p;
  p.min_diversity = 0.0;  // as OpenCV on grey
  MserDetector own(p);
  auto opencv = cv::MSER::create(p.delta, p.min_area, p.max_area, p.max_variation);
  std::vector<std::vector<cv::Point>> regions;
  std::vector<cv::Rect> boxes;
  double own_ms = 0, opencv_ms = 0, own_regions = 0, opencv_regions = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const cv::Mat& image = images[i++ % images.size()];
    double t = threadMs();
    own_regions += static_cast<double>(own.detect(image).size());
    own_ms += (threadMs() - t);
    t = threadMs();
    opencv->detectRegions(image, regions, boxes);
    opencv_ms += (threadMs() - t);
    opencv_regions += static_cast<double>(regions.size());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["own_ms"] = own_ms / n;
  state.counters["opencv_ms"] = opencv_ms / n;
  state.counters["ratio_opencv_over_own"] = opencv_ms / own_ms;
  state.counters["own_regions"] = own_regions / n;
  state.counters["opencv_regions"] = opencv_regions / n;
}

void BM_CompareMserRendered(benchmark::State& state) { compare(state, renderedFrames()); }
void BM_CompareMserBlobs(benchmark::State& state) { compare(state, blobImages()); }
BENCHMARK(BM_CompareMserRendered)->Unit(benchmark::kMillisecond)->Iterations(24);
BENCHMARK(BM_CompareMserBlobs)->Unit(benchmark::kMillisecond)->Iterations(24);

}  // namespace
}  // namespace cuefusion::features

BENCHMARK_MAIN();
