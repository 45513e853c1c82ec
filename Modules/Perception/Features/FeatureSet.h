#pragma once
#include <opencv2/core.hpp>
#include <vector>

namespace cuefusion::features {

/// Local features of one image: keypoints and their 128-d descriptors (row i for keypoint i).
struct FeatureSet {
  std::vector<cv::KeyPoint>
      keypoints;        ///< size = 2 * sigma (OpenCV's convention), angle in degrees
  cv::Mat descriptors;  ///< CV_32F, keypoints.size() x 128 (empty when none)
  [[nodiscard]] int size() const { return static_cast<int>(keypoints.size()); }
};

/// Descriptor length of SIFT: 4 x 4 cells x 8 orientation bins.
inline constexpr int kSiftDescriptorLength = 128;

}  // namespace cuefusion::features
