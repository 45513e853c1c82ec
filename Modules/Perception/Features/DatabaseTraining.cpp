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
                   int background_margin_px, cv::Mat& obstacle, cv::Mat& background) {
  obstacle.release();
  background.release();
  for (int i = 0; i < features.size(); ++i) {
    bool in_box = false;
    bool near_box = false;
    for (const cv::Rect& box : obstacles) {
      in_box = in_box || inside(features.keypoints[i], box, 0);
      near_box = near_box || inside(features.keypoints[i], box, background_margin_px);
    }
    if (in_box)
      obstacle.push_back(features.descriptors.row(i));
    else if (!near_box)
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
    splitFeatures(features, labelled.obstacles, parameters.background_margin_px, obstacle,
                  background);
    local.obstacle_features += obstacle.rows;
    local.background_features += background.rows;
    database.add(obstacle, FeatureLabel::obstacle);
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
