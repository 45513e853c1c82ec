// ObstacleModel per-cycle cost with three obstacles seen by all three schemes, against a
// baseline of one Kalman predict + update in the same process (compare the ratio, not ms).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "Modules/Modeling/ObstacleModel/ObstacleModel.h"

namespace cuefusion {
namespace {

void BM_KalmanPredictUpdateBaseline(benchmark::State& state) {
  ObstacleKalmanFilter filter({2.0, 0.5}, Eigen::Matrix2d::Identity() * 0.1, 0.3);
  Pose2D delta;
  delta.translation_m = {0.006, 0.0};
  for (auto _ : state) {
    filter.predict(delta, 1.0 / 30.0, {});
    filter.updatePosition({2.0, 0.5}, Eigen::Matrix2d::Identity() * 0.01);
    benchmark::DoNotOptimize(filter.state());
  }
}
BENCHMARK(BM_KalmanPredictUpdateBaseline);

void BM_ObstacleModelCycle(benchmark::State& state) {
  const int obstacles = static_cast<int>(state.range(0));
  ObstacleModel model;
  model.setErrorModels(SchemeErrorModels::paperDefaults());
  FrameInfo frame;
  OdometryData odometry;
  JointAngles joints;
  SonarObstaclePercept sonar;
  ColorObstaclePercept color;
  FeatureObstaclePercept features;
  model.frame.bind(frame);
  model.odometry.bind(odometry);
  model.joints.bind(joints);
  model.sonar.bind(sonar);
  model.color.bind(color);
  model.features.bind(features);
  TrackedObstacles out;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (auto _ : state) {
    frame.time_s += frame.cycle_time_s;
    odometry.pose.translation_m.x() += 0.2 * frame.cycle_time_s;
    color.obstacles.clear();
    features.obstacles.clear();
    for (int k = 0; k < obstacles; ++k) {
      const double bearing = -0.3 + 0.6 * k / std::max(1, obstacles - 1);
      const double distance = 1.0 + 0.8 * k;
      ImageObstacle o;
      o.bearing_rad = bearing + 0.01 * noise(rng);
      o.distance_m = distance + 0.1 * noise(rng);
      color.obstacles.push_back(o);
      o.distance_m = distance + 0.5 * noise(rng);
      features.obstacles.push_back(o);
    }
    sonar.valid = true;
    sonar.distance_m = 1.0 + 0.02 * noise(rng);
    sonar.side = SonarObstaclePercept::Side::right;
    sonar.bearing_rad = -0.4363;
    model.update(out);
    benchmark::DoNotOptimize(out.obstacles.data());
  }
}
BENCHMARK(BM_ObstacleModelCycle)->Arg(1)->Arg(3)->Arg(8);

}  // namespace
}  // namespace cuefusion

BENCHMARK_MAIN();
