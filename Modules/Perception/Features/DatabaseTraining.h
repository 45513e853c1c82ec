#pragma once
// Bootstrap learning of a descriptor database (paper section 4.1-4.2): features inside the
// known obstacle boxes go to the obstacle set, features well outside every box to the
// background set; near-duplicates are removed; the group-box -> full-box calibration is
// learned from the features found on each obstacle.

#include <opencv2/core.hpp>
#include <vector>

#include "Modules/Perception/Features/DescriptorDatabase.h"
#include "Modules/Perception/Features/FeatureExtractor.h"
#include "Modules/Perception/Features/FeatureGrouping.h"

namespace cuefusion::features {

/// A training image (BGR or grey) with the true image boxes of its obstacles (maybe none).
struct LabelledImage {
  cv::Mat image;
  std::vector<cv::Rect> obstacles;
  /// Per box, whether it shows the whole obstacle (not occluded); empty: every box that does
  /// not touch the image border. Only whole boxes give features votes (FeatureVote).
  std::vector<bool> whole;
  /// Per box, the image box of the whole obstacle when it is known from its position (e.g.
  /// the known place projected through the camera; it may extend beyond the image); a box of
  /// zero height: unknown. Where known, the box's features vote with it even when the
  /// obstacle is cut by the border or occluded.
  std::vector<cv::Rect2d> full;
};

/// How a database is built.
struct DatabaseTrainingParameters {
  double duplicate_ratio = 0.5;     ///< near-duplicate if d1 <= ratio * d2 (0: keep all)
  int background_margin_px = 8;     ///< background features stay this far outside every box
  int match_threshold = 5;          ///< stored in the database (paper: 5; tune on validation)
  int min_calibration_matches = 3;  ///< groups smaller than this do not calibrate the box
  GroupingParameters grouping;
};

/// What training found, for progress output and tests.
struct DatabaseTrainingReport {
  int images = 0;
  int obstacle_features = 0;    ///< before duplicate removal
  int background_features = 0;  ///< before duplicate removal
  int duplicates_removed = 0;
};

/// The features of one labelled image split into obstacle and background descriptors; each
/// obstacle feature's vote (where its box is, in units of its size) if asked: from the box's
/// `full` box where known, else from the box itself — invalid when it touches the image border
/// (`image_size`) or is not whole (`whole`, per box, if given).
void splitFeatures(const FeatureSet& features, const std::vector<cv::Rect>& obstacles,
                   int background_margin_px, cv::Mat& obstacle, cv::Mat& background,
                   std::vector<FeatureVote>* votes = nullptr, cv::Size image_size = {},
                   const std::vector<bool>* whole = nullptr,
                   const std::vector<cv::Rect2d>* full = nullptr);

/// Builds a database with `extractor` (its kind and parameters are stored in it).
DescriptorDatabase trainDescriptorDatabase(FeatureExtractor& extractor,
                                           const std::vector<LabelledImage>& images,
                                           const DatabaseTrainingParameters& parameters,
                                           DatabaseTrainingReport* report = nullptr);

/// The group-box/true-box pair of each obstacle whose inside features form a group of at
/// least min_matches (the largest such group), for learnBoxCalibration.
void collectBoxPairs(const std::vector<cv::KeyPoint>& keypoints,
                     const std::vector<cv::Rect>& obstacles, const GroupingParameters& grouping,
                     int min_matches, std::vector<BoxPair>& pairs);

}  // namespace cuefusion::features
