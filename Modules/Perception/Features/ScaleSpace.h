#pragma once
// A small Gaussian pyramid built once per frame, from which each keypoint's orientation and
// descriptor patches are resampled at the keypoint's own scale (instead of a full DoG pyramid).

#include <opencv2/core.hpp>
#include <vector>

namespace cuefusion::features {

/// Float pyramid in half-octave steps: level 0 is the lightly smoothed image, level k is
/// 2^(k/2) times smaller (odd levels start from a resized copy), so a patch sampled at any
/// scale finds a level whose blur is within a factor sqrt(2) of the same relative blur.
class ScaleSpace {
 public:
  /// Builds the pyramid of an 8-bit grey image (levels stop below min_size_px on a side).
  void build(const cv::Mat& grey, int max_levels = 12, int min_size_px = 16);
  [[nodiscard]] bool empty() const { return levels_.empty(); }
  [[nodiscard]] int levelCount() const { return static_cast<int>(levels_.size()); }
  [[nodiscard]] const cv::Mat& level(int index) const { return levels_[index]; }
  /// Size of one pixel of level `index` in level-0 pixels.
  [[nodiscard]] double scale(int index) const { return scales_[index]; }
  /// The level whose pixel spacing is at most `spacing_px` (level-0 pixels) and closest to it.
  [[nodiscard]] int levelForSpacing(double spacing_px) const;

 private:
  std::vector<cv::Mat> levels_;  ///< CV_32F
  std::vector<double> scales_;
};

/// Bilinear sample of a CV_32F image with replicated borders.
inline float sampleBilinear(const cv::Mat& image, float x, float y) {
  const int w = image.cols;
  const int h = image.rows;
  x = x < 0.f ? 0.f : (x > static_cast<float>(w - 1) ? static_cast<float>(w - 1) : x);
  y = y < 0.f ? 0.f : (y > static_cast<float>(h - 1) ? static_cast<float>(h - 1) : y);
  const int x0 = static_cast<int>(x);
  const int y0 = static_cast<int>(y);
  const int x1 = x0 + 1 < w ? x0 + 1 : x0;
  const int y1 = y0 + 1 < h ? y0 + 1 : y0;
  const float fx = x - static_cast<float>(x0);
  const float fy = y - static_cast<float>(y0);
  const float* r0 = image.ptr<float>(y0);
  const float* r1 = image.ptr<float>(y1);
  const float top = r0[x0] + fx * (r0[x1] - r0[x0]);
  const float bottom = r1[x0] + fx * (r1[x1] - r1[x0]);
  return top + fy * (bottom - top);
}

}  // namespace cuefusion::features
