#pragma once
// Synthetic scenes for the feature tests: a background of random rectangles and a textured
// "robot" (the same pattern of blobs every time) pasted at a known place.

#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <random>

namespace cuefusion::features::test {

inline int uniformInt(std::mt19937_64& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
}

/// 640x480 grey background: smooth shading and random axis-aligned rectangles.
inline cv::Mat makeBackground(std::uint64_t seed, int width = 640, int height = 480) {
  std::mt19937_64 rng(seed);
  cv::Mat image(height, width, CV_8UC1, cv::Scalar(110));
  for (int i = 0; i < 25; ++i) {
    const int x = uniformInt(rng, 0, width - 1), y = uniformInt(rng, 0, height - 1);
    cv::rectangle(image, cv::Rect(x, y, uniformInt(rng, 20, 160), uniformInt(rng, 10, 60)),
                  cv::Scalar(uniformInt(rng, 60, 160)), -1);
  }
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1.2);
  return image;
}

/// The object's texture (w x h, grey): strong blobs and bars on a light body, fixed pattern.
inline cv::Mat makeObjectTexture(int width = 120, int height = 200) {
  std::mt19937_64 rng(4242);
  cv::Mat texture(height, width, CV_8UC1, cv::Scalar(215));
  for (int i = 0; i < 22; ++i) {
    const cv::Point centre(uniformInt(rng, 8, width - 8), uniformInt(rng, 8, height - 8));
    const cv::Size axes(uniformInt(rng, 4, 14), uniformInt(rng, 4, 12));
    cv::ellipse(texture, centre, axes, uniformInt(rng, 0, 179), 0, 360,
                cv::Scalar(uniformInt(rng, 0, 70)), -1);
  }
  for (int i = 0; i < 4; ++i)
    cv::rectangle(texture,
                  cv::Rect(uniformInt(rng, 0, width - 30), uniformInt(rng, 0, height - 10), 30, 6),
                  cv::Scalar(20), -1);
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), 0.8);
  return texture;
}

/// Pastes the object texture (scaled) with its top-left at (x, y); returns its box.
inline cv::Rect pasteObject(cv::Mat& image, int x, int y, double scale = 1.0) {
  cv::Mat texture = makeObjectTexture();
  if (scale != 1.0) cv::resize(texture, texture, cv::Size(), scale, scale, cv::INTER_AREA);
  const cv::Rect box =
      cv::Rect(x, y, texture.cols, texture.rows) & cv::Rect(0, 0, image.cols, image.rows);
  texture(cv::Rect(0, 0, box.width, box.height)).copyTo(image(box));
  return box;
}

inline cv::Mat toBgr(const cv::Mat& grey) {
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

}  // namespace cuefusion::features::test
