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
  database_.classify(detection.features.descriptors, detection.labels);
  detection.groups =
      groupObstacleFeatures(detection.features.keypoints, detection.labels, grouping_);
  return detection;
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
