#include "Modules/Perception/Features/ScaleSpace.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cuefusion::features {

void ScaleSpace::build(const cv::Mat& grey, int max_levels, int min_size_px) {
  levels_.clear();
  scales_.clear();
  if (grey.empty()) return;
  cv::Mat base;
  grey.convertTo(base, CV_32F);
  // A light blur (sigma 0.8) so level 0 is not aliased when sampled at about one pixel.
  cv::GaussianBlur(base, base, cv::Size(5, 5), 0.8, 0.8, cv::BORDER_REPLICATE);
  // The half-octave chain starts from level 0 blurred to sqrt(2) x its blur, then resized.
  cv::Mat half;
  cv::GaussianBlur(base, half, cv::Size(5, 5), 0.6, 0.6, cv::BORDER_REPLICATE);
  const double root2 = std::sqrt(2.0);
  cv::resize(half, half,
             cv::Size(static_cast<int>(std::lround(base.cols / root2)),
                      static_cast<int>(std::lround(base.rows / root2))),
             0, 0, cv::INTER_LINEAR);
  std::vector<cv::Mat> chains[2] = {{base}, {half}};
  for (int k = 0; k < max_levels; ++k) {
    const int chain = k % 2;
    const std::size_t index = static_cast<std::size_t>(k / 2);
    std::vector<cv::Mat>& levels = chains[chain];
    while (levels.size() <= index) {
      const cv::Mat& last = levels.back();
      cv::Mat next;
      cv::pyrDown(last, next, cv::Size(), cv::BORDER_REPLICATE);
      levels.push_back(next);
    }
    const cv::Mat& level = levels[index];
    if (level.cols < min_size_px || level.rows < min_size_px) break;
    levels_.push_back(level);
    // Exact pixel size of this level (sizes are rounded when resizing).
    scales_.push_back(static_cast<double>(grey.cols) / level.cols);
  }
}

int ScaleSpace::levelForSpacing(double spacing_px) const {
  int best = 0;
  for (int k = 1; k < levelCount(); ++k)
    if (scales_[k] <= spacing_px) best = k;
  return best;
}

}  // namespace cuefusion::features
