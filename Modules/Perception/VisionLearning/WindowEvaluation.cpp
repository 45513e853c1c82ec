#include "Modules/Perception/VisionLearning/WindowEvaluation.h"

#include <chrono>

#include "Modules/Perception/Features/FeatureGrouping.h"

namespace cuefusion::vision {

cv::Rect negativeWindow(const cv::Size& image, const std::vector<cv::Rect>& robots, std::size_t i) {
  const cv::Rect& box = robots[i];
  const int w = std::min(box.width, image.width);
  const int h = std::min(box.height, image.height);
  const int nx = image.width - w + 1;
  const int ny = image.height - h + 1;
  if (nx <= 0 || ny <= 0) return {};
  const int step = std::max(4, std::min(w, h) / 4);
  // Start at a position that differs per box so windows spread over the image.
  const long positions = static_cast<long>((nx + step - 1) / step) * ((ny + step - 1) / step);
  const long start = static_cast<long>((i * 7919) % static_cast<std::size_t>(positions));
  const int columns = (nx + step - 1) / step;
  for (long k = 0; k < positions; ++k) {
    const long p = (start + k) % positions;
    const cv::Rect window(static_cast<int>(p % columns) * step,
                          static_cast<int>(p / columns) * step, w, h);
    bool free = true;
    for (const cv::Rect& r : robots) free = free && (window & r).area() == 0;
    if (free) return window;
  }
  return {};
}

SiftRecognizer trainOnCsv(const std::vector<CsvImage>& images,
                          const features::MserSiftParameters& parameters) {
  std::vector<features::LabelledImage> labelled;
  labelled.reserve(images.size());
  for (const CsvImage& image : images)
    labelled.push_back({loadCsvImage(image), image.robots, {}, {}});
  SiftRecognizer recognizer(parameters, features::DatabaseTrainingParameters{});
  recognizer.train(labelled);
  return recognizer;
}

WindowEvaluation evaluateWindows(SiftRecognizer& recognizer, const std::vector<CsvImage>& images,
                                 int threshold) {
  WindowEvaluation result;
  if (threshold <= 0) threshold = recognizer.database().match_threshold;
  double total_ms = 0.0;
  for (const CsvImage& image : images) {
    const cv::Mat bgr = loadCsvImage(image);
    // Tool code, not a module: the wall clock is what the report's test time measures.
    const auto start = std::chrono::steady_clock::now();
    const features::FeatureDetection d = recognizer.detect(bgr);
    total_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t i = 0; i < image.robots.size(); ++i) {
      ++result.n_pos;
      const cv::Rect2d box(image.robots[i]);
      if (features::obstacleMatchesIn(d.features.keypoints, d.labels, box) >= threshold)
        ++result.true_positives;
      const cv::Rect window = negativeWindow(bgr.size(), image.robots, i);
      if (window.area() == 0) {
        ++result.unplaced_negatives;
        continue;
      }
      ++result.n_neg;
      if (features::obstacleMatchesIn(d.features.keypoints, d.labels, cv::Rect2d(window)) <
          threshold)
        ++result.true_negatives;
    }
  }
  result.test_ms_per_image = images.empty() ? 0.0 : total_ms / static_cast<double>(images.size());
  return result;
}

}  // namespace cuefusion::vision
