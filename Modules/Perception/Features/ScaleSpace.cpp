#include "Modules/Perception/Features/ScaleSpace.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cuefusion::features {

void ScaleSpace::build(const cv::Mat& grey, int max_levels, int min_size_px) {
  levels_.clear();
  if (grey.empty()) return;
  cv::Mat base;
  grey.convertTo(base, CV_32F);
  // A light blur (sigma 0.8) so level 0 is not aliased when sampled at about one pixel.
  cv::GaussianBlur(base, base, cv::Size(5, 5), 0.8, 0.8, cv::BORDER_REPLICATE);
  levels_.push_back(base);
  while (static_cast<int>(levels_.size()) < max_levels) {
    const cv::Mat& last = levels_.back();
    if (last.cols / 2 < min_size_px || last.rows / 2 < min_size_px) break;
    cv::Mat next;
    cv::pyrDown(last, next, cv::Size(), cv::BORDER_REPLICATE);
    levels_.push_back(next);
  }
}

int ScaleSpace::levelForSpacing(double spacing_px) const {
  if (!(spacing_px > 1.0)) return 0;
  const int level = static_cast<int>(std::floor(std::log2(spacing_px)));
  return std::min(level, levelCount() - 1);
}

}  // namespace cuefusion::features
