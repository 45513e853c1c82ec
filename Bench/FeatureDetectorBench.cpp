// Per-frame time of MSER-SIFT vs OpenCV's full SIFT vs FERN on the same rendered 640x480
// Sim2D frames (ten-robot match scene), single-threaded, in one process; training time per
// image. BM_Compare* time both methods on every frame inside one benchmark and report the
// ratio (sift_ms / other_ms) as a counter, so the ratio comes from one run on one machine.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "Modules/Perception/Features/DatabaseTraining.h"
#include "Modules/Perception/Features/DogSiftExtractor.h"
#include "Modules/Perception/Features/FeatureObstacleDetector.h"
#include "Modules/Perception/Features/FernClassifier.h"
#include "Modules/Perception/Features/MserSiftExtractor.h"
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

/// Rendered frames with the image boxes of the visible robots and boxes.
const std::vector<LabelledImage>& frames() {
  static const std::vector<LabelledImage> images = [] {
    cv::setNumThreads(1);
    std::vector<LabelledImage> out;
    const sim2d::RenderScene scene = sim2d::demoMatchScene(7);
    sim2d::CameraRenderer renderer(scene);
    for (int i = 0; i < 20; ++i) {
      const sim2d::CameraView view =
          sim2d::demoView(scene, i % 10, 0.4 * std::sin(0.9 * i), 0.25 + 0.05 * (i % 3));
      sim2d::RenderedFrame frame =
          renderer.render(scene, view, false, static_cast<std::uint64_t>(i));
      LabelledImage labelled{frame.bgr, {}, {}, {}};
      for (const GroundTruthObstacle& o : frame.visible)
        if (o.in_view && o.is_robot)
          labelled.obstacles.emplace_back(o.box_x_px, o.box_y_px, o.box_width_px, o.box_height_px);
      out.push_back(std::move(labelled));
    }
    return out;
  }();
  return images;
}

/// The first half trains, the second half is timed.
std::vector<LabelledImage> trainingHalf() { return {frames().begin(), frames().begin() + 10}; }
const LabelledImage& testFrame(std::int64_t i) {
  return frames()[10 + static_cast<std::size_t>(i % 10)];
}

void BM_MserSiftExtract(benchmark::State& state) {
  MserSiftExtractor extractor;
  std::int64_t i = 0;
  double features = 0;
  for (auto _ : state) features += extractor.extract(toGrey(testFrame(i++).image)).size();
  state.counters["features"] = features / static_cast<double>(state.iterations());
}
BENCHMARK(BM_MserSiftExtract)->Unit(benchmark::kMillisecond);

void BM_OpenCvMserOnly(benchmark::State& state) {
  auto mser = cv::MSER::create();
  std::vector<std::vector<cv::Point>> regions;
  std::vector<cv::Rect> boxes;
  std::int64_t i = 0;
  for (auto _ : state) mser->detectRegions(toGrey(testFrame(i++).image), regions, boxes);
}
BENCHMARK(BM_OpenCvMserOnly)->Unit(benchmark::kMillisecond);

void BM_OwnMserOnly(benchmark::State& state) {
  MserDetector mser;
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(mser.detect(toGrey(testFrame(i++).image)));
}
BENCHMARK(BM_OwnMserOnly)->Unit(benchmark::kMillisecond);

void BM_OpenCvSiftDetectAndCompute(benchmark::State& state) {
  DogSiftExtractor extractor;
  std::int64_t i = 0;
  double features = 0;
  for (auto _ : state) features += extractor.extract(toGrey(testFrame(i++).image)).size();
  state.counters["features"] = features / static_cast<double>(state.iterations());
}
BENCHMARK(BM_OpenCvSiftDetectAndCompute)->Unit(benchmark::kMillisecond);

/// Detector = extraction + nearest neighbours against the trained database + grouping.
void BM_CompareDetectors(benchmark::State& state) {
  const auto training = trainingHalf();
  MserSiftExtractor mser_trainer;
  DogSiftExtractor dog_trainer;
  FeatureObstacleDetector mser(std::make_unique<MserSiftExtractor>(),
                               trainDescriptorDatabase(mser_trainer, training, {}));
  FeatureObstacleDetector dog(std::make_unique<DogSiftExtractor>(),
                              trainDescriptorDatabase(dog_trainer, training, {}));
  FernParameters fern_parameters;
  FernClassifier fern(fern_parameters);
  fern.train(training);
  double mser_ms = 0, dog_ms = 0, fern_ms = 0, mser_extract_ms = 0, dog_extract_ms = 0;
  MserSiftExtractor mser_only;
  DogSiftExtractor dog_only;
  std::int64_t i = 0;
  for (auto _ : state) {
    const cv::Mat grey = toGrey(testFrame(i++).image);
    double t = threadMs();
    benchmark::DoNotOptimize(dog.detect(grey));
    dog_ms += (threadMs() - t);
    t = threadMs();
    benchmark::DoNotOptimize(mser.detect(grey));
    mser_ms += (threadMs() - t);
    t = threadMs();
    benchmark::DoNotOptimize(fern.detect(grey));
    fern_ms += (threadMs() - t);
    t = threadMs();
    benchmark::DoNotOptimize(dog_only.extract(grey));
    dog_extract_ms += (threadMs() - t);
    t = threadMs();
    benchmark::DoNotOptimize(mser_only.extract(grey));
    mser_extract_ms += (threadMs() - t);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["sift_detector_ms"] = dog_ms / n;
  state.counters["mser_sift_detector_ms"] = mser_ms / n;
  state.counters["fern_detector_ms"] = fern_ms / n;
  state.counters["sift_extract_ms"] = dog_extract_ms / n;
  state.counters["mser_sift_extract_ms"] = mser_extract_ms / n;
  state.counters["ratio_detector_sift_over_mser_sift"] = dog_ms / mser_ms;
  state.counters["ratio_extract_sift_over_mser_sift"] = dog_extract_ms / mser_extract_ms;
  state.counters["ratio_detector_sift_over_fern"] = dog_ms / fern_ms;
  state.counters["mser_sift_db"] = mser.database().size();
  state.counters["sift_db"] = dog.database().size();
}
BENCHMARK(BM_CompareDetectors)->Unit(benchmark::kMillisecond)->Iterations(20);

/// Training time per image: features + database (incl. duplicate removal) or fern tables.
void BM_CompareTraining(benchmark::State& state) {
  const auto training = trainingHalf();
  double mser_ms = 0, dog_ms = 0, fern_ms = 0;
  for (auto _ : state) {
    MserSiftExtractor mser;
    double t = threadMs();
    benchmark::DoNotOptimize(trainDescriptorDatabase(mser, training, {}));
    mser_ms += (threadMs() - t);
    DogSiftExtractor dog;
    t = threadMs();
    benchmark::DoNotOptimize(trainDescriptorDatabase(dog, training, {}));
    dog_ms += (threadMs() - t);
    FernClassifier fern{FernParameters{}};
    t = threadMs();
    fern.train(training);
    fern_ms += (threadMs() - t);
  }
  const double images =
      static_cast<double>(state.iterations()) * static_cast<double>(training.size());
  state.counters["mser_sift_train_ms_per_image"] = mser_ms / images;
  state.counters["sift_train_ms_per_image"] = dog_ms / images;
  state.counters["fern_train_ms_per_image"] = fern_ms / images;
  state.counters["ratio_fern_over_mser_sift_train"] = fern_ms / mser_ms;
}
BENCHMARK(BM_CompareTraining)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace cuefusion::features

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
