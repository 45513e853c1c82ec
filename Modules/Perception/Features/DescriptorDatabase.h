#pragma once
// The learned obstacle and background descriptor sets (paper section 4.2): nearest-neighbour
// labelling, near-duplicate removal with the closest / second-closest ratio [Lowe], and a
// compact binary file with a header and a checksum.

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "Modules/Perception/Features/BoxCalibration.h"
#include "Modules/Perception/Features/FeatureLabel.h"

namespace cuefusion::features {

/// Obstacle and background descriptors (128-d, values 0..255) with what built them.
class DescriptorDatabase {
 public:
  std::string kind;            ///< extractor kind ("mser_sift", "dog_sift")
  std::string extractor_yaml;  ///< the extractor's parameters when it was built
  int match_threshold = 5;     ///< obstacle matches that make a region an obstacle (paper: 5)
  BoxCalibration calibration;  ///< group box -> full obstacle box

  /// Appends the rows of a CV_32F N x 128 matrix with one label.
  void add(const cv::Mat& descriptors, FeatureLabel label);
  [[nodiscard]] int size() const { return descriptors_.rows; }
  [[nodiscard]] bool empty() const { return descriptors_.rows == 0; }
  [[nodiscard]] int count(FeatureLabel label) const;
  [[nodiscard]] const cv::Mat& descriptors() const { return descriptors_; }
  [[nodiscard]] const std::vector<FeatureLabel>& labels() const { return labels_; }

  /// The label of each query row's Euclidean nearest neighbour (brute force); distances
  /// (L2) if asked. An empty database labels everything background.
  void classify(const cv::Mat& queries, std::vector<FeatureLabel>& labels,
                std::vector<float>* distances = nullptr) const;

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
  cv::Mat descriptors_;  ///< CV_32F
  std::vector<FeatureLabel> labels_;
};

}  // namespace cuefusion::features
