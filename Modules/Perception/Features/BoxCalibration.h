#pragma once
// Feature groups rarely cover a whole robot (features cluster on its textured parts), so the
// robot's full image box is predicted from the group's box with ratios learned in training.

#include <opencv2/core.hpp>
#include <vector>

namespace cuefusion::features {

/// Maps a feature group's box to the obstacle's full image box (learned, stored in models).
struct BoxCalibration {
  double height_ratio = 1.0;     ///< full height / group height
  double width_ratio = 1.0;      ///< full width / group width
  double center_x_offset = 0.0;  ///< (full centre x - group centre x) / group width
  double bottom_offset = 0.5;    ///< (full bottom - group centre y) / group height
  int samples = 0;               ///< training pairs it was learned from (0: defaults)

  /// The predicted full box of a group box.
  [[nodiscard]] cv::Rect2d apply(const cv::Rect2d& group_box) const;
};

/// One training pair: the box of the features found on an obstacle and its true box.
struct BoxPair {
  cv::Rect2d group_box;
  cv::Rect2d truth_box;
};

/// Medians of the ratios over the pairs (robust to groups on single parts); defaults if none.
BoxCalibration learnBoxCalibration(const std::vector<BoxPair>& pairs);

}  // namespace cuefusion::features
