// ColorMap on one rendered 640x480 frame: the colour-table lookup alone (the baseline, what
// ColorMap did before its lighting correction) against the whole module, under the light the
// table was learned for (estimate only), under crossing's second light (estimate, correct,
// look up) and without the correction, single-threaded in this process.
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core/utility.hpp>

#include "Framework/ConfigPaths.h"
#include "Framework/Math/CameraGeometry.h"
#include "Modules/Perception/ColorMap/ColorMap.h"
#include "Sim2D/Camera/CameraRenderer.h"

namespace cuefusion {
namespace {

/// A blue robot 1.2 m ahead and one 2.5 m ahead, rendered under `dimmed` or the default light.
sim2d::RenderedFrame frame(bool dimmed, CameraInfo& info) {
  sim2d::RenderScene scene;
  if (dimmed) {
    scene.lighting.gain = 0.8;
    scene.lighting.color_cast = {1.05, 1.0, 0.95};
    scene.lighting.noise_sigma = 4.0;
  }
  sim2d::RenderRobot self;
  scene.robots.push_back(self);
  for (const auto& [id, x, y] : {std::tuple{1, 1.2, 0.1}, std::tuple{2, 2.5, -0.4}}) {
    sim2d::RenderRobot other;
    other.id = id;
    other.team = sim2d::TeamColor::blue;
    other.pose = {{x, y}, 3.0};
    scene.robots.push_back(other);
  }
  sim2d::CameraView view;
  view.robot_id = 0;
  view.info = makeCameraInfo(640, 480, 58.0 * M_PI / 180.0);
  info = view.info;
  sim2d::CameraRenderer renderer(scene);
  return renderer.render(scene, view, false, 7);
}

ColorTable learnedTable() {
  return ColorTable::load(ConfigPaths{defaultConfigRoot(), "", ""}.learned("color_map.bin"));
}

void BM_ColorTableLookupOnly(benchmark::State& state) {
  cv::setNumThreads(1);
  CameraInfo info;
  const sim2d::RenderedFrame f = frame(state.range(0) != 0, info);
  const ColorTable table = learnedTable();
  cv::Mat labels;
  for (auto _ : state) {
    table.classifyBgr(f.bgr, labels);
    benchmark::DoNotOptimize(labels.data);
  }
}
BENCHMARK(BM_ColorTableLookupOnly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_ColorMapModule(benchmark::State& state) {
  cv::setNumThreads(1);
  CameraInfo info;
  const sim2d::RenderedFrame f = frame(state.range(0) == 1, info);
  ColorMap module;
  ColorMapParameters parameters;
  parameters.illumination.enabled = state.range(0) != 2;  // 2: as before the correction
  module.setParameters(parameters);
  module.setTable(learnedTable());
  CameraImage image;
  image.bgr = f.bgr;
  CameraMatrix matrix;
  matrix.camera_to_robot = cameraToRobot(HeadKinematics{}, 0.0, 0.35);
  matrix.valid = true;
  module.image.bind(image);
  module.camera_info.bind(info);
  module.camera_matrix.bind(matrix);
  ColorSegmentation segmentation;
  ColorObstaclePercept percept;
  for (auto _ : state) {
    module.update(segmentation);
    module.update(percept);
    benchmark::DoNotOptimize(percept.obstacles.data());
  }
  state.counters["corrected"] = segmentation.illumination_corrected ? 1 : 0;
  state.counters["robots"] = static_cast<double>(percept.obstacles.size());
}
/// 0: learned light, 1: crossing's second light, 2: learned light without the correction.
BENCHMARK(BM_ColorMapModule)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cuefusion

BENCHMARK_MAIN();
