#pragma once
// Obstacle-labelled features are grouped into image regions by single-linkage clustering of
// their centres (two features link when closer than link_px + link_factor * the larger of
// their scales), so a group follows the extent of the object whatever its distance. A group
// with at least `threshold` obstacle features is an obstacle (paper section 4.2).

#include <opencv2/core.hpp>
#include <vector>

#include "Modules/Perception/Features/FeatureLabel.h"

namespace cuefusion::features {

/// How features are grouped into regions.
struct GroupingParameters {
  double link_px = 16.0;       ///< fixed part of the link distance
  double link_factor = 1.5;    ///< times the larger sigma (KeyPoint.size / 2) of the pair
  double extent_factor = 1.0;  ///< a feature spans +- extent_factor * sigma in the group box
  template <class V>
  void visit(V& v) {
    v("link_px", link_px);
    v("link_factor", link_factor);
    v("extent_factor", extent_factor);
  }
};

/// One group of obstacle-labelled features.
struct FeatureGroup {
  cv::Rect2d box;            ///< bounding box of the members' extents, pixels
  std::vector<int> members;  ///< keypoint indices
  /// The whole obstacle's box voted by the members (median of their matched training
  /// features' geometry, FeatureVote); width 0 when no member had a vote.
  cv::Rect2d voted_box;
  int votes = 0;  ///< members that voted
  [[nodiscard]] int matches() const { return static_cast<int>(members.size()); }
};

/// Groups the keypoints labelled obstacle (labels[i] for keypoints[i]); largest first.
std::vector<FeatureGroup> groupObstacleFeatures(const std::vector<cv::KeyPoint>& keypoints,
                                                const std::vector<FeatureLabel>& labels,
                                                const GroupingParameters& parameters);

/// Obstacle-labelled keypoints whose centre lies inside a window (image-level evaluation).
int obstacleMatchesIn(const std::vector<cv::KeyPoint>& keypoints,
                      const std::vector<FeatureLabel>& labels, const cv::Rect2d& window);

}  // namespace cuefusion::features
