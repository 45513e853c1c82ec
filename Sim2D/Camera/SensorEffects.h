#pragma once
// The camera sensor applied to a rendered frame: scene lighting (gain and colour cast, per
// channel lookup tables), optional optical blur, and Gaussian pixel noise read from a
// precomputed table at per-row offsets derived from the frame seed (no random generator runs
// per pixel, yet every frame seed gives its own noise).

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "Sim2D/Camera/RenderScene.h"

namespace cuefusion::sim2d {

/// Lighting, blur and noise for CV_8UC3 frames.
class SensorEffects {
 public:
  SensorEffects();

  /// Applies lighting, blur (if any) and noise in place; deterministic for frame_seed.
  void apply(cv::Mat& bgr, const Lighting& lighting, std::uint64_t frame_seed);

 private:
  static constexpr std::size_t kTableSize = 1 << 16;
  std::vector<double> standard_normal_;  ///< N(0, 1), padded for one row
  std::vector<std::int8_t> scaled_;      ///< standard_normal_ * sigma, rounded and clipped
  double scaled_sigma_ = -1.0;           ///< the sigma scaled_ was made for
};

/// SplitMix64: a well-mixed 64-bit hash of a seed (to derive row offsets and sub-seeds).
std::uint64_t mixSeed(std::uint64_t x);

}  // namespace cuefusion::sim2d
