#include "Modules/Perception/Features/FeatureObstacleDetector.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace cuefusion::features {

int FeatureDetection::obstacleMatches() const {
  return static_cast<int>(std::count(labels.begin(), labels.end(), FeatureLabel::obstacle));
}

FeatureObstacleDetector::FeatureObstacleDetector(std::unique_ptr<FeatureExtractor> extractor,
                                                 DescriptorDatabase database,
                                                 GroupingParameters grouping)
    : extractor_(std::move(extractor)), database_(std::move(database)), grouping_(grouping) {}

FeatureDetection FeatureObstacleDetector::detect(const cv::Mat& grey, int threshold_override) {
  FeatureDetection detection;
  detection.threshold = threshold_override > 0 ? threshold_override : database_.match_threshold;
  detection.features = extractor_->extract(grey);
  database_.nearest(detection.features.descriptors, detection.nearest);
  labelAndGroup(detection, database_, database_.rule, grouping_);
  return detection;
}

void labelAndGroup(FeatureDetection& detection, const DescriptorDatabase& database,
                   const MatchRule& rule, const GroupingParameters& grouping) {
  detection.labels.resize(detection.nearest.size());
  for (std::size_t i = 0; i < detection.nearest.size(); ++i)
    detection.labels[i] = labelOf(detection.nearest[i], rule);
  detection.groups =
      groupObstacleFeatures(detection.features.keypoints, detection.labels, grouping);
  for (FeatureGroup& group : detection.groups)
    voteGroupBox(group, detection.features.keypoints, detection.nearest, database);
  if (!(rule.vote_tolerance > 0.0)) return;
  // Spatial consistency: members must vote for (about) their group's box.
  bool changed = false;
  for (const FeatureGroup& group : detection.groups) {
    const cv::Rect2d& box = group.voted_box;
    for (const int k : group.members) {
      const int row = detection.nearest[static_cast<std::size_t>(k)].obstacle_row;
      const FeatureVote* v = row < 0 ? nullptr : &database.votes()[static_cast<std::size_t>(row)];
      bool consistent = v && v->valid() && group.votes > 0;
      if (consistent) {
        const cv::KeyPoint& p = detection.features.keypoints[static_cast<std::size_t>(k)];
        const double bottom = p.pt.y + v->dy * p.size;
        const double height = v->height * p.size;
        consistent = std::abs(bottom - (box.y + box.height)) <= rule.vote_tolerance * box.height &&
                     std::max(height, box.height) <=
                         (1.0 + rule.vote_tolerance) * std::min(height, box.height);
      }
      if (!consistent) {
        detection.labels[static_cast<std::size_t>(k)] = FeatureLabel::background;
        changed = true;
      }
    }
  }
  if (!changed) return;
  detection.groups =
      groupObstacleFeatures(detection.features.keypoints, detection.labels, grouping);
  for (FeatureGroup& group : detection.groups)
    voteGroupBox(group, detection.features.keypoints, detection.nearest, database);
}

namespace {
double median(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  return 0.5 * (*middle + *std::max_element(values.begin(), middle));
}
}  // namespace

void voteGroupBox(FeatureGroup& group, const std::vector<cv::KeyPoint>& keypoints,
                  const std::vector<NearestPair>& nearest, const DescriptorDatabase& database) {
  std::vector<double> cx, bottom, height, width;
  for (const int k : group.members) {
    const int row = nearest[static_cast<std::size_t>(k)].obstacle_row;
    if (row < 0) continue;
    const FeatureVote& v = database.votes()[static_cast<std::size_t>(row)];
    if (!v.valid()) continue;
    const cv::KeyPoint& p = keypoints[static_cast<std::size_t>(k)];
    cx.push_back(p.pt.x + v.dx * p.size);
    bottom.push_back(p.pt.y + v.dy * p.size);
    height.push_back(v.height * p.size);
    width.push_back(v.width * p.size);
  }
  group.votes = static_cast<int>(cx.size());
  group.voted_box = {};
  if (cx.empty()) return;
  const double h = median(height), w = median(width), x = median(cx), b = median(bottom);
  group.voted_box = cv::Rect2d(x - 0.5 * w, b - h, w, h);
}

cv::Mat toGrey(const cv::Mat& image) {
  cv::Mat grey;
  if (image.empty()) return grey;
  if (image.type() == CV_8UC3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.type() == CV_8UC1)
    grey = image;
  return grey;
}

}  // namespace cuefusion::features
