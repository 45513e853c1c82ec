#pragma once
// The learned obstacle and background descriptor sets (paper section 4.2): nearest-neighbour
// labelling, near-duplicate removal with the closest / second-closest ratio [Lowe], and a
// compact binary file with a header and a checksum.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "Modules/Perception/Features/BoxCalibration.h"
#include "Modules/Perception/Features/FeatureLabel.h"

namespace cuefusion::features {

/// Where an obstacle training feature sat on its obstacle, in units of its KeyPoint.size
/// (scale-covariant, so it holds at any distance): the obstacle's full image box seen from the
/// feature. A matched test feature votes with its nearest obstacle descriptor's geometry for
/// the box of the whole obstacle (implicit shape model, Leibe et al. 2004). NaN: unknown
/// (background rows, or the training box was cut by the image border).
struct FeatureVote {
  float dx = std::numeric_limits<float>::quiet_NaN();      ///< box centre x - feature x
  float dy = std::numeric_limits<float>::quiet_NaN();      ///< box bottom y - feature y
  float height = std::numeric_limits<float>::quiet_NaN();  ///< box height
  float width = std::numeric_limits<float>::quiet_NaN();   ///< box width
  [[nodiscard]] bool valid() const {
    return std::isfinite(dx) && std::isfinite(dy) && height > 0 && width > 0;
  }
};

/// How a query is labelled from its nearest obstacle (distance d_o) and nearest background
/// (d_b) descriptor: obstacle iff d_o < ratio * d_b and (max_distance <= 0 or d_o <=
/// max_distance). ratio 1, no limit and no vote check is the paper's plain nearest neighbour.
struct MatchRule {
  double ratio = 1.0;
  double max_distance = 0.0;
  /// Spatial consistency (0: off): an obstacle-labelled feature whose vote (FeatureVote)
  /// disagrees with its group's median vote — bottom off by more than this fraction of the
  /// voted height, or height off by more than 1 + this factor — or that has no vote is
  /// relabelled background, and the rest is regrouped (FeatureObstacleDetector).
  double vote_tolerance = 0.0;
  /// Geometric plausibility in the decision (0: off): a group counts only when the box its
  /// members vote for is where a robot standing on the ground can be seen through the camera
  /// matrix — the ground distance of its bottom and the distance from the known robot height
  /// against its height agree within this factor (and lie within 8 m); groups without votes
  /// never count. Needs the camera matrix (locateObstacle, LocationParameters).
  double max_distance_disagreement = 0.0;
};

/// One query's nearest obstacle and background descriptors.
struct NearestPair {
  float obstacle_distance = std::numeric_limits<float>::infinity();
  float background_distance = std::numeric_limits<float>::infinity();
  int obstacle_row = -1;  ///< database row of the nearest obstacle descriptor
};

/// The label of a query under a rule.
FeatureLabel labelOf(const NearestPair& nearest, const MatchRule& rule);

/// Obstacle and background descriptors (128-d, values 0..255) with what built them.
class DescriptorDatabase {
 public:
  std::string kind;            ///< extractor kind ("mser_sift", "dog_sift")
  std::string extractor_yaml;  ///< the extractor's parameters when it was built
  int match_threshold = 5;     ///< obstacle matches that make a region an obstacle (paper: 5)
  BoxCalibration calibration;  ///< group box -> full obstacle box (groups without votes)
  MatchRule rule;              ///< learned with the threshold on the validation set

  /// Appends the rows of a CV_32F N x 128 matrix with one label (and their votes, if any).
  void add(const cv::Mat& descriptors, FeatureLabel label,
           const std::vector<FeatureVote>* votes = nullptr);
  [[nodiscard]] int size() const { return descriptors_.rows; }
  [[nodiscard]] bool empty() const { return descriptors_.rows == 0; }
  [[nodiscard]] int count(FeatureLabel label) const;
  [[nodiscard]] const cv::Mat& descriptors() const { return descriptors_; }
  [[nodiscard]] const std::vector<FeatureLabel>& labels() const { return labels_; }

  [[nodiscard]] const std::vector<FeatureVote>& votes() const { return votes_; }

  /// The label of each query row under `rule` from its Euclidean nearest obstacle and
  /// background neighbours (brute force); the distance (L2) to the nearest of all if asked.
  /// An empty database labels everything background.
  void classify(const cv::Mat& queries, std::vector<FeatureLabel>& labels,
                std::vector<float>* distances = nullptr) const;
  /// The nearest obstacle and background descriptor of each query row (threshold-free
  /// evidence: tuning evaluates every rule from one pass).
  void nearest(const cv::Mat& queries, std::vector<NearestPair>& out) const;

  /// Removes near-duplicates within each class: a descriptor whose nearest other descriptor
  /// d1 (of the same class, earlier and kept) is much closer than its second nearest d2
  /// (d1 <= ratio * d2), or identical, is dropped. Returns how many were removed.
  int removeNearDuplicates(double ratio);

  /// Writes the binary file (throws cuefusion::Error naming the file on failure).
  void save(const std::filesystem::path& file) const;
  /// Reads a file written by save(); a missing, truncated, corrupt (checksum) or
  /// wrong-version file throws cuefusion::Error naming the file and the problem.
  static DescriptorDatabase load(const std::filesystem::path& file);

 private:
  void reindex();
  cv::Mat descriptors_;  ///< CV_32F
  std::vector<FeatureLabel> labels_;
  std::vector<FeatureVote> votes_;   ///< per row
  cv::Mat class_rows_[2];            ///< the rows of each label (background, obstacle)
  std::vector<int> class_index_[2];  ///< their database rows
};

}  // namespace cuefusion::features
