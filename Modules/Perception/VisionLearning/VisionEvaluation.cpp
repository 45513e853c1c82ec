#include "Modules/Perception/VisionLearning/VisionEvaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "Framework/Math/CameraGeometry.h"

namespace cuefusion::vision {

Stat statOf(const std::vector<double>& values) {
  Stat s;
  if (values.empty()) return s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  double sq = 0.0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sq / static_cast<double>(values.size()));
  return s;
}

bool groupOnBox(const cv::Rect2d& group, const cv::Rect& box) {
  const cv::Rect2d b(box.x, box.y, box.width, box.height);
  const double inside = (group & b).area();
  if (group.area() <= 0) return b.contains({group.x, group.y});
  return inside >= 0.25 * group.area();
}

ImageCamera cameraOf(const VisionSample& sample) {
  ImageCamera camera;
  camera.matrix.camera_to_robot =
      cameraToRobot(sample.view.kinematics, sample.view.head_yaw_rad, sample.view.head_pitch_rad);
  camera.matrix.valid = true;
  camera.info = sample.view.info;
  return camera;
}

ImageEvidence evidenceOf(const std::vector<ObstacleGroup>& groups, const VisionSample& sample) {
  ImageEvidence e;
  e.positive = sample.has_obstacle;
  for (const ObstacleGroup& g : groups) {
    e.any_matches = std::max(e.any_matches, g.matches);
    for (const cv::Rect& box : sample.target_boxes)
      if (groupOnBox(g.box, box)) e.target_matches = std::max(e.target_matches, g.matches);
  }
  return e;
}

std::vector<ImageEvidence> collectEvidence(Recognizer& recognizer,
                                           const std::vector<VisionSample>& samples,
                                           const std::function<void(int, int)>& progress) {
  std::vector<ImageEvidence> evidence;
  evidence.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    // Experiment tooling, not a module: the wall clock is what Table 3 measures.
    const ImageCamera camera = cameraOf(samples[i]);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<ObstacleGroup> groups = recognizer.groups(samples[i].bgr, &camera);
    const auto stop = std::chrono::steady_clock::now();
    ImageEvidence e = evidenceOf(groups, samples[i]);
    e.test_ms = std::chrono::duration<double, std::milli>(stop - start).count();
    evidence.push_back(e);
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(samples.size()));
  }
  return evidence;
}

Confusion confusionAt(const std::vector<ImageEvidence>& evidence, int threshold,
                      const std::vector<int>* subset) {
  Confusion c;
  auto count = [&](const ImageEvidence& e) {
    if (e.positive) {
      ++c.positives;
      if (e.target_matches >= threshold) ++c.true_positives;
    } else {
      ++c.negatives;
      if (e.any_matches < threshold) ++c.true_negatives;
    }
  };
  if (subset) {
    for (int i : *subset) count(evidence[static_cast<std::size_t>(i)]);
  } else {
    for (const ImageEvidence& e : evidence) count(e);
  }
  return c;
}

int bestThreshold(const std::vector<ImageEvidence>& evidence, int max_threshold) {
  int best = 1;
  double best_accuracy = -1.0;
  for (int t = 1; t <= max_threshold; ++t) {
    const double a = confusionAt(evidence, t).accuracy();
    if (a > best_accuracy + 1e-12) {
      best_accuracy = a;
      best = t;
    }
  }
  return best;
}

std::vector<std::vector<int>> drawSubsets(int total, int pick, int repeats, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<int>> subsets;
  std::vector<int> all(static_cast<std::size_t>(total));
  std::iota(all.begin(), all.end(), 0);
  pick = std::min(pick, total);
  for (int r = 0; r < repeats; ++r) {
    // Partial Fisher-Yates with our own index draws (std::shuffle's algorithm is unspecified).
    std::vector<int> order = all;
    for (int i = 0; i < pick; ++i) {
      const auto span = static_cast<std::uint64_t>(total - i);
      const int j = i + static_cast<int>(rng() % span);
      std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
    }
    order.resize(static_cast<std::size_t>(pick));
    std::sort(order.begin(), order.end());
    subsets.push_back(std::move(order));
  }
  return subsets;
}

std::vector<features::LabelledImage> labelledImages(const std::vector<VisionSample>& samples) {
  std::vector<features::LabelledImage> images;
  images.reserve(samples.size());
  for (const VisionSample& s : samples) {
    features::LabelledImage image{s.bgr, s.robot_boxes, {}};
    for (const GroundTruthObstacle& robot : s.robots)
      image.whole.push_back(robot.visible_fraction >= 0.95);
    images.push_back(std::move(image));
  }
  return images;
}

ProtocolResult runProtocol(const std::vector<ImageEvidence>& evidence, int threshold, int pick,
                           int repeats, std::uint64_t seed) {
  ProtocolResult result;
  std::vector<double> tp, tn, ms;
  for (const std::vector<int>& subset :
       drawSubsets(static_cast<int>(evidence.size()), pick, repeats, seed)) {
    const Confusion c = confusionAt(evidence, threshold, &subset);
    result.repeats.push_back(c);
    tp.push_back(c.tpRate());
    tn.push_back(c.tnRate());
    for (int i : subset) ms.push_back(evidence[static_cast<std::size_t>(i)].test_ms);
  }
  result.tp_rate = statOf(tp);
  result.tn_rate = statOf(tn);
  result.test_ms = statOf(ms);
  return result;
}

}  // namespace cuefusion::vision
