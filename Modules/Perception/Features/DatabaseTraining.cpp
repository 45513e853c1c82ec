#include "Modules/Perception/Features/DatabaseTraining.h"

#include "Modules/Perception/Features/FeatureObstacleDetector.h"

namespace cuefusion::features {

namespace {
bool inside(const cv::KeyPoint& keypoint, const cv::Rect& box, int margin) {
  const double x = keypoint.pt.x;
  const double y = keypoint.pt.y;
  return x >= box.x - margin && x < box.x + box.width + margin && y >= box.y - margin &&
         y < box.y + box.height + margin;
}
}  // namespace

void splitFeatures(const FeatureSet& features, const std::vector<cv::Rect>& obstacles,
                   int background_margin_px, cv::Mat& obstacle, cv::Mat& background,
                   std::vector<FeatureVote>* votes, cv::Size image_size,
                   const std::vector<bool>* whole, const std::vector<cv::Rect2d>* full) {
  obstacle.release();
  background.release();
  if (votes) votes->clear();
  for (int i = 0; i < features.size(); ++i) {
    const cv::Rect* first_box = nullptr;
    const cv::Rect2d* first_full = nullptr;
    bool first_whole = true;
    bool near_box = false;
    for (std::size_t b = 0; b < obstacles.size(); ++b) {
      const cv::Rect& box = obstacles[b];
      if (!first_box && inside(features.keypoints[i], box, 0)) {
        first_box = &box;
        first_whole = !whole || b >= whole->size() || (*whole)[b];
        if (full && b < full->size() && (*full)[b].height > 0.0 && (*full)[b].width > 0.0)
          first_full = &(*full)[b];
      }
      near_box = near_box || inside(features.keypoints[i], box, background_margin_px);
    }
    if (first_box) {
      obstacle.push_back(features.descriptors.row(i));
      if (!votes) continue;
      const cv::Rect& b = *first_box;
      const cv::KeyPoint& k = features.keypoints[i];
      const bool cut = b.x <= 0 || b.y <= 0 || b.x + b.width >= image_size.width ||
                       b.y + b.height >= image_size.height;
      FeatureVote v;
      if (first_full && k.size > 0.f) {
        const cv::Rect2d& f = *first_full;
        v.dx = static_cast<float>((f.x + 0.5 * f.width - k.pt.x) / k.size);
        v.dy = static_cast<float>((f.y + f.height - k.pt.y) / k.size);
        v.height = static_cast<float>(f.height / k.size);
        v.width = static_cast<float>(f.width / k.size);
      } else if (!cut && first_whole && k.size > 0.f) {
        v.dx = (static_cast<float>(b.x) + 0.5f * static_cast<float>(b.width) - k.pt.x) / k.size;
        v.dy = (static_cast<float>(b.y + b.height) - k.pt.y) / k.size;
        v.height = static_cast<float>(b.height) / k.size;
        v.width = static_cast<float>(b.width) / k.size;
      }
      votes->push_back(v);
    } else if (!near_box)
      background.push_back(features.descriptors.row(i));
  }
}

void collectBoxPairs(const std::vector<cv::KeyPoint>& keypoints,
                     const std::vector<cv::Rect>& obstacles, const GroupingParameters& grouping,
                     int min_matches, std::vector<BoxPair>& pairs) {
  for (const cv::Rect& box : obstacles) {
    std::vector<FeatureLabel> labels(keypoints.size(), FeatureLabel::background);
    for (std::size_t i = 0; i < keypoints.size(); ++i)
      if (inside(keypoints[i], box, 0)) labels[i] = FeatureLabel::obstacle;
    const auto groups = groupObstacleFeatures(keypoints, labels, grouping);
    if (groups.empty() || groups.front().matches() < min_matches) continue;
    pairs.push_back({groups.front().box, cv::Rect2d(box)});
  }
}

DescriptorDatabase trainDescriptorDatabase(FeatureExtractor& extractor,
                                           const std::vector<LabelledImage>& images,
                                           const DatabaseTrainingParameters& parameters,
                                           DatabaseTrainingReport* report) {
  DescriptorDatabase database;
  database.kind = extractor.kind();
  database.extractor_yaml = extractor.parametersYaml();
  database.match_threshold = std::max(1, parameters.match_threshold);
  DatabaseTrainingReport local;
  std::vector<BoxPair> pairs;
  for (const LabelledImage& labelled : images) {
    const cv::Mat grey = toGrey(labelled.image);
    if (grey.empty()) continue;
    ++local.images;
    const FeatureSet features = extractor.extract(grey);
    cv::Mat obstacle, background;
    std::vector<FeatureVote> votes;
    splitFeatures(features, labelled.obstacles, parameters.background_margin_px, obstacle,
                  background, &votes, grey.size(), &labelled.whole, &labelled.full);
    local.obstacle_features += obstacle.rows;
    local.background_features += background.rows;
    database.add(obstacle, FeatureLabel::obstacle, &votes);
    database.add(background, FeatureLabel::background);
    collectBoxPairs(features.keypoints, labelled.obstacles, parameters.grouping,
                    parameters.min_calibration_matches, pairs);
  }
  if (parameters.duplicate_ratio > 0.0)
    local.duplicates_removed = database.removeNearDuplicates(parameters.duplicate_ratio);
  database.calibration = learnBoxCalibration(pairs);
  if (report) *report = local;
  return database;
}

}  // namespace cuefusion::features
