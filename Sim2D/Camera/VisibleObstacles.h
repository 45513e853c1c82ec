#pragma once
// Ground truth of the obstacles in one frame from the slot mask: the tight box of each
// obstacle's visible pixels and its visible fraction (visible pixels over the pixels its
// polygons cover when drawn alone on an unclipped canvas).

#include <opencv2/core.hpp>
#include <vector>

#include "Sim2D/Camera/FramePainter.h"

namespace cuefusion::sim2d {

/// Pixel statistics of one obstacle slot.
struct SlotCoverage {
  int visible_pixels = 0;
  cv::Rect box;               ///< tight box of the visible pixels
  int unoccluded_pixels = 0;  ///< drawn alone, without the image border (within the guard band)
};

/// Measures slots with reusable scratch buffers.
class CoverageMeter {
 public:
  /// Coverage of `slot` given the frame's slot mask and the painter's polygons of that slot.
  SlotCoverage measure(const cv::Mat& slots, const FramePainter& painter, int slot);

 private:
  cv::Mat canvas_;
  std::vector<cv::Point> shifted_;
};

}  // namespace cuefusion::sim2d
