#include "Sim2D/Camera/Texture.h"

#include <opencv2/imgproc.hpp>

namespace cuefusion::sim2d {

void Texture::build(const cv::Mat& level0, double texel_size_m, bool tiled, int max_levels) {
  levels.clear();
  levels.push_back(level0.clone());
  texel_m = texel_size_m;
  wrap = tiled;
  while (static_cast<int>(levels.size()) < max_levels && levels.back().cols >= 4 &&
         levels.back().rows >= 4) {
    cv::Mat half;
    cv::resize(levels.back(), half, cv::Size(levels.back().cols / 2, levels.back().rows / 2), 0, 0,
               cv::INTER_AREA);
    levels.push_back(half);
  }
  texels_per_m_x.clear();
  texels_per_m_y.clear();
  for (const cv::Mat& level : levels) {
    texels_per_m_x.push_back(static_cast<float>(level.cols / (level0.cols * texel_m)));
    texels_per_m_y.push_back(static_cast<float>(level.rows / (level0.rows * texel_m)));
  }
}

}  // namespace cuefusion::sim2d
