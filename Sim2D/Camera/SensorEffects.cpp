#include "Sim2D/Camera/SensorEffects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace cuefusion::sim2d {

namespace {
constexpr std::size_t kMaxRowValues = std::size_t{3} * 4096;  // widest supported row (4096 px)
}

std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

SensorEffects::SensorEffects() {
  std::mt19937_64 rng(0x6E6F697365ull);  // fixed: the noise is chosen by frame_seed offsets
  std::normal_distribution<double> normal(0.0, 1.0);
  standard_normal_.resize(kTableSize + kMaxRowValues);
  for (std::size_t i = 0; i < kTableSize; ++i) standard_normal_[i] = normal(rng);
  for (std::size_t i = 0; i < kMaxRowValues; ++i) {
    standard_normal_[kTableSize + i] = standard_normal_[i];
  }
}

void SensorEffects::apply(cv::Mat& bgr, const Lighting& lighting, std::uint64_t frame_seed) {
  const int cols3 = bgr.cols * 3;
  // Per-channel gain in 1/256 steps, repeated along a row so that the loop vectorises.
  std::vector<std::int32_t> gain_q8(static_cast<std::size_t>(cols3));
  bool unit_gain = true;
  for (int i = 0; i < cols3; ++i) {
    const double factor = std::clamp(lighting.gain * lighting.color_cast[i % 3], 0.0, 16.0);
    gain_q8[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(std::lround(factor * 256.0));
    unit_gain = unit_gain && gain_q8[static_cast<std::size_t>(i)] == 256;
  }
  const bool blur = lighting.blur_sigma_px > 0.05;
  if (!unit_gain && blur) {
    for (int r = 0; r < bgr.rows; ++r) {
      std::uint8_t* p = bgr.ptr<std::uint8_t>(r);
      for (int i = 0; i < cols3; ++i) {
        p[i] = static_cast<std::uint8_t>(
            std::min(255, (p[i] * gain_q8[static_cast<std::size_t>(i)] + 128) >> 8));
      }
    }
    unit_gain = true;
  }
  if (blur) cv::GaussianBlur(bgr, bgr, cv::Size(0, 0), lighting.blur_sigma_px);
  // Noise in whole grey levels, at most +-127 (sigma up to 40 keeps 3 sigma unclipped).
  const double sigma = std::clamp(lighting.noise_sigma, 0.0, 40.0);
  if (sigma != scaled_sigma_) {
    scaled_.resize(standard_normal_.size());
    for (std::size_t i = 0; i < standard_normal_.size(); ++i) {
      scaled_[i] = static_cast<std::int8_t>(
          std::clamp(std::lround(standard_normal_[i] * sigma), -127L, 127L));
    }
    scaled_sigma_ = sigma;
  }
  if (sigma == 0.0 && unit_gain) return;
  const std::uint64_t frame = mixSeed(frame_seed);
  const std::int32_t* gain = gain_q8.data();
  for (int r = 0; r < bgr.rows; ++r) {
    std::uint8_t* p = bgr.ptr<std::uint8_t>(r);
    // Rows wider than the padding are done in chunks, each from its own offset.
    for (int begin = 0; begin < cols3; begin += static_cast<int>(kMaxRowValues)) {
      const std::uint64_t key =
          frame + (static_cast<std::uint64_t>(r) << 8) + static_cast<std::uint64_t>(begin);
      const std::int8_t* noise = scaled_.data() + (mixSeed(key) & (kTableSize - 1));
      std::uint8_t* q = p + begin;
      const int n = std::min(cols3, begin + static_cast<int>(kMaxRowValues)) - begin;
      if (unit_gain) {
        for (int i = 0; i < n; ++i) {
          const int v = q[i] + noise[i];
          q[i] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
        }
      } else {
        const std::int32_t* g = gain + begin;
        for (int i = 0; i < n; ++i) {
          const int v = ((q[i] * g[i] + 128) >> 8) + noise[i];
          q[i] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
        }
      }
    }
  }
}

}  // namespace cuefusion::sim2d
