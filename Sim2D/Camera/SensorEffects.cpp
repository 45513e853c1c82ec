#include "Sim2D/Camera/SensorEffects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace cuefusion::sim2d {

namespace {
constexpr std::size_t kMaxRowValues = 3 * 4096;  // widest supported row (4096 px)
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
  standard_normal_q10_.resize(kTableSize + kMaxRowValues);
  for (std::size_t i = 0; i < kTableSize; ++i) {
    standard_normal_q10_[i] =
        static_cast<std::int16_t>(std::clamp(std::lround(normal(rng) * 1024.0), -8000L, 8000L));
  }
  for (std::size_t i = 0; i < kMaxRowValues; ++i) {
    standard_normal_q10_[kTableSize + i] = standard_normal_q10_[i];
  }
}

void SensorEffects::apply(cv::Mat& bgr, const Lighting& lighting, std::uint64_t frame_seed) const {
  const int cols3 = bgr.cols * 3;
  // Per-channel gain in 1/256 steps, repeated along a row so that the loop vectorises.
  std::vector<std::int32_t> gain_q8(static_cast<std::size_t>(cols3));
  for (int i = 0; i < cols3; ++i) {
    const double factor = std::clamp(lighting.gain * lighting.color_cast[i % 3], 0.0, 16.0);
    gain_q8[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(std::lround(factor * 256.0));
  }
  const bool blur = lighting.blur_sigma_px > 0.05;
  const int sigma_q6 =
      static_cast<int>(std::lround(std::clamp(lighting.noise_sigma, 0.0, 100.0) * 64));
  if (blur) {
    for (int r = 0; r < bgr.rows; ++r) {
      std::uint8_t* p = bgr.ptr<std::uint8_t>(r);
      for (int i = 0; i < cols3; ++i) {
        p[i] = static_cast<std::uint8_t>(
            std::min(255, (p[i] * gain_q8[static_cast<std::size_t>(i)] + 128) >> 8));
      }
    }
    cv::GaussianBlur(bgr, bgr, cv::Size(0, 0), lighting.blur_sigma_px);
    std::fill(gain_q8.begin(), gain_q8.end(), 256);
  }
  const std::uint64_t frame = mixSeed(frame_seed);
  const std::int32_t* gain = gain_q8.data();
  for (int r = 0; r < bgr.rows; ++r) {
    std::uint8_t* p = bgr.ptr<std::uint8_t>(r);
    // Rows wider than the padding are done in chunks, each from its own offset.
    for (int begin = 0; begin < cols3; begin += static_cast<int>(kMaxRowValues)) {
      const std::uint64_t key =
          frame + (static_cast<std::uint64_t>(r) << 8) + static_cast<std::uint64_t>(begin);
      const std::int16_t* noise = standard_normal_q10_.data() + (mixSeed(key) & (kTableSize - 1));
      const int end = std::min(cols3, begin + static_cast<int>(kMaxRowValues));
      for (int i = begin; i < end; ++i) {
        // Gain (q8) then noise: q10 * q6 = q16, rounded back to grey levels.
        const int lit = (p[i] * gain[i] + 128) >> 8;
        const int n = (noise[i - begin] * sigma_q6 + (1 << 15)) >> 16;
        p[i] = static_cast<std::uint8_t>(std::clamp(lit + n, 0, 255));
      }
    }
  }
}

}  // namespace cuefusion::sim2d
