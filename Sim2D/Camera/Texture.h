#pragma once
// A mip-mapped BGR texture in metres: level k has texels 2^k times larger than level 0, so
// distant surfaces are sampled from a pre-averaged level instead of aliasing.

#include <opencv2/core.hpp>
#include <vector>

namespace cuefusion::sim2d {

/// A texture with a texel size in metres and a chain of halved levels.
struct Texture {
  std::vector<cv::Mat> levels;        ///< CV_8UC3, level 0 first
  double texel_m = 0.01;              ///< level-0 texel edge
  bool wrap = false;                  ///< tiles the plane (width and height powers of two)
  std::vector<float> texels_per_m_x;  ///< per level (levels are halved, rounded down)
  std::vector<float> texels_per_m_y;

  /// Builds the levels from a level-0 image by area-averaged halving.
  void build(const cv::Mat& level0, double texel_size_m, bool tiled, int max_levels = 4);
};

}  // namespace cuefusion::sim2d
