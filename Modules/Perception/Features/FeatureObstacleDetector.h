#pragma once
// The classifier shared by MSERSIFTDetector and DoGSIFTDetector: extract features, label each
// by its nearest neighbour in the database, group the obstacle-labelled ones, and keep the
// groups with at least the database's match threshold.

#include <memory>
#include <vector>

#include "Modules/Perception/Features/DescriptorDatabase.h"
#include "Modules/Perception/Features/FeatureExtractor.h"
#include "Modules/Perception/Features/FeatureGrouping.h"

namespace cuefusion::features {

/// Everything one frame's classification produced.
struct FeatureDetection {
  FeatureSet features;
  std::vector<NearestPair> nearest;  ///< per keypoint: nearest obstacle / background rows
  std::vector<FeatureLabel> labels;  ///< per keypoint
  std::vector<FeatureGroup> groups;  ///< all groups, largest first
  int threshold = 0;                 ///< groups with matches() >= threshold are obstacles
  [[nodiscard]] int obstacleMatches() const;
};

/// Extractor + database + grouping.
class FeatureObstacleDetector {
 public:
  FeatureObstacleDetector(std::unique_ptr<FeatureExtractor> extractor, DescriptorDatabase database,
                          GroupingParameters grouping = {});
  /// Classifies an 8-bit grey image; threshold_override > 0 replaces the learned threshold.
  FeatureDetection detect(const cv::Mat& grey, int threshold_override = 0);
  [[nodiscard]] const DescriptorDatabase& database() const { return database_; }
  [[nodiscard]] FeatureExtractor& extractor() { return *extractor_; }
  [[nodiscard]] const GroupingParameters& grouping() const { return grouping_; }

 private:
  std::unique_ptr<FeatureExtractor> extractor_;
  DescriptorDatabase database_;
  GroupingParameters grouping_;
};

/// Labels the keypoints of `detection` (features and nearest filled) under `rule`, groups the
/// obstacle-labelled ones and gives each group the box its members vote for (from `database`'s
/// votes): what detect() does after the nearest-neighbour pass; tuning calls it per rule.
void labelAndGroup(FeatureDetection& detection, const DescriptorDatabase& database,
                   const MatchRule& rule, const GroupingParameters& grouping);

/// The median box voted by a group's members (voted_box, votes of `group`).
void voteGroupBox(FeatureGroup& group, const std::vector<cv::KeyPoint>& keypoints,
                  const std::vector<NearestPair>& nearest, const DescriptorDatabase& database);

/// An 8-bit grey copy of a BGR (CV_8UC3) or grey (CV_8UC1) image; empty for anything else.
cv::Mat toGrey(const cv::Mat& image);

}  // namespace cuefusion::features
