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

cv::Rect2d projectedRobotBox(const VisionSample& sample, const GroundTruthObstacle& robot,
                             double height_m) {
  const ImageCamera camera = cameraOf(sample);
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / 16.0;
    for (const double z : {0.0, height_m}) {
      const Eigen::Vector3d p(robot.position_m.x() + robot.radius_m * std::cos(a),
                              robot.position_m.y() + robot.radius_m * std::sin(a), z);
      const auto pixel = projectToImage(camera.matrix.camera_to_robot, camera.info, p, 0.05);
      if (!pixel) return {};
      x0 = std::min(x0, pixel->x());
      x1 = std::max(x1, pixel->x());
      y0 = std::min(y0, pixel->y());
      y1 = std::max(y1, pixel->y());
    }
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

namespace {
double medianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool touchesBorder(const cv::Rect& b, const cv::Mat& image) {
  return b.x <= 0 || b.y <= 0 || b.x + b.width >= image.cols || b.y + b.height >= image.rows;
}
}  // namespace

std::vector<features::LabelledImage> labelledImages(const std::vector<VisionSample>& samples,
                                                    bool known_places) {
  std::vector<features::LabelledImage> images;
  images.reserve(samples.size());
  for (const VisionSample& s : samples) {
    features::LabelledImage image{s.bgr, s.robot_boxes, {}, {}};
    for (const GroundTruthObstacle& robot : s.robots)
      image.whole.push_back(robot.visible_fraction >= 0.95);
    images.push_back(std::move(image));
  }
  if (!known_places) return images;
  // Projected box -> rendered box, from the whole robots (in units of the projected height).
  std::vector<double> dx, dy, h, w;
  for (std::size_t i = 0; i < samples.size(); ++i)
    for (std::size_t r = 0; r < samples[i].robots.size(); ++r) {
      const cv::Rect& b = samples[i].robot_boxes[r];
      if (!images[i].whole[r] || touchesBorder(b, samples[i].bgr)) continue;
      const cv::Rect2d p = projectedRobotBox(samples[i], samples[i].robots[r]);
      if (!(p.height > 1.0)) continue;
      dx.push_back((b.x + 0.5 * b.width - (p.x + 0.5 * p.width)) / p.height);
      dy.push_back((b.y + b.height - (p.y + p.height)) / p.height);
      h.push_back(b.height / p.height);
      w.push_back(b.width / p.height);
    }
  if (h.size() < 3) return images;  // too few whole robots to map the convention
  const double mdx = medianOf(dx), mdy = medianOf(dy), mh = medianOf(h), mw = medianOf(w);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    images[i].full.assign(samples[i].robots.size(), cv::Rect2d());
    for (std::size_t r = 0; r < samples[i].robots.size(); ++r) {
      if (images[i].whole[r] && !touchesBorder(samples[i].robot_boxes[r], samples[i].bgr))
        continue;  // its rendered box is whole: votes from it, as without known places
      const cv::Rect2d p = projectedRobotBox(samples[i], samples[i].robots[r]);
      if (!(p.height > 1.0)) continue;
      const double cx = p.x + 0.5 * p.width + mdx * p.height;
      const double bottom = p.y + p.height + mdy * p.height;
      const double height = mh * p.height, width = mw * p.height;
      images[i].full[r] = cv::Rect2d(cx - 0.5 * width, bottom - height, width, height);
    }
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
