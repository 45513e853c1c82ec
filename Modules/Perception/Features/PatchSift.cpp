#include "Modules/Perception/Features/PatchSift.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core/hal/hal.hpp>

namespace cuefusion::features {

namespace {
constexpr int kOrientationRadius = 8;       // disc radius in samples
constexpr float kOrientationExtent = 4.5f;  // disc radius in sigma (OpenCV: 3 * 1.5)
constexpr float kOrientationWeight = 1.5f;  // Gaussian weight, in sigma
constexpr int kOrientationBins = 36;
constexpr float kPeakRatio = 0.8f;
constexpr int kCells = 4;
constexpr int kBins = 8;
constexpr float kCellWidth = 3.0f;  // sigma per cell (OpenCV: SIFT_DESCR_SCL_FCTR)
constexpr float kClip = 0.2f;
constexpr float kTwoPi = 6.283185307179586f;

/// Pixel spacing on the chosen level and the keypoint there (pyrDown and resize keep pixel
/// centres at s * x + (s - 1) / 2 in level-0 pixels for a level of pixel size s).
struct LevelFrame {
  const cv::Mat* image;
  float x, y, spacing;
};
LevelFrame frameOn(const ScaleSpace& space, float x, float y, float spacing_px) {
  const int level = space.levelForSpacing(spacing_px);
  const auto scale = static_cast<float>(space.scale(level));
  const float shift = 0.5f * (scale - 1.f);
  return {&space.level(level), (x - shift) / scale, (y - shift) / scale, spacing_px / scale};
}
}  // namespace

PatchSift::PatchSift(int samples_per_cell) : samples_per_cell_(std::max(2, samples_per_cell)) {
  const float spacing_sigma = kOrientationExtent / kOrientationRadius;
  for (int v = -kOrientationRadius; v <= kOrientationRadius; ++v) {
    for (int u = -kOrientationRadius; u <= kOrientationRadius; ++u) {
      if (u * u + v * v > kOrientationRadius * kOrientationRadius) continue;
      const float r2 = static_cast<float>(u * u + v * v) * spacing_sigma * spacing_sigma;
      ori_u_.push_back(static_cast<float>(u));
      ori_v_.push_back(static_cast<float>(v));
      ori_w_.push_back(std::exp(-r2 / (2.f * kOrientationWeight * kOrientationWeight)));
    }
  }
  // Descriptor samples cover bin coordinates (-1, kCells) like OpenCV's window: 5 cells.
  const int side = (kCells + 1) * samples_per_cell_;
  const float s = static_cast<float>(samples_per_cell_);
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      const float cu = (static_cast<float>(c) - 0.5f * static_cast<float>(side - 1)) / s;
      const float cv = (static_cast<float>(r) - 0.5f * static_cast<float>(side - 1)) / s;
      des_cbin_.push_back(cu + 0.5f * kCells - 0.5f);
      des_rbin_.push_back(cv + 0.5f * kCells - 0.5f);
      des_w_.push_back(std::exp(-(cu * cu + cv * cv) / (0.5f * kCells * kCells)));
    }
  }
}

void PatchSift::orientations(const ScaleSpace& space, float x, float y, float sigma,
                             int max_orientations, std::vector<float>& out) {
  out.clear();
  if (space.empty() || !(sigma > 0.f)) return;
  const LevelFrame f = frameOn(space, x, y, sigma * kOrientationExtent / kOrientationRadius);
  const int side = 2 * kOrientationRadius + 3;  // disc plus a one-sample border
  grid_.resize(static_cast<std::size_t>(side) * side);
  const int centre = side / 2;  // the grid's middle sample (integer by design)
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c)
      grid_[r * side + c] =
          sampleBilinear(*f.image, f.x + static_cast<float>(c - centre) * f.spacing,
                         f.y + static_cast<float>(r - centre) * f.spacing);
  const std::size_t n = ori_u_.size();
  gx_.resize(n);
  gy_.resize(n);
  angle_.resize(n);
  magnitude_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = static_cast<int>(ori_u_[i]) + side / 2;
    const int r = static_cast<int>(ori_v_[i]) + side / 2;
    gx_[i] = grid_[r * side + c + 1] - grid_[r * side + c - 1];
    gy_[i] = grid_[(r + 1) * side + c] - grid_[(r - 1) * side + c];
  }
  cv::hal::fastAtan32f(gy_.data(), gx_.data(), angle_.data(), static_cast<int>(n), true);
  cv::hal::magnitude32f(gx_.data(), gy_.data(), magnitude_.data(), static_cast<int>(n));
  std::array<float, kOrientationBins + 4> raw{};
  for (std::size_t i = 0; i < n; ++i) {
    int bin = static_cast<int>(std::lround(angle_[i] * (kOrientationBins / 360.f)));
    if (bin >= kOrientationBins) bin -= kOrientationBins;
    raw[bin + 2] += ori_w_[i] * magnitude_[i];
  }
  raw[0] = raw[kOrientationBins];
  raw[1] = raw[kOrientationBins + 1];
  raw[kOrientationBins + 2] = raw[2];
  raw[kOrientationBins + 3] = raw[3];
  std::array<float, kOrientationBins> hist{};
  for (int i = 0; i < kOrientationBins; ++i)
    hist[i] = (raw[i] + raw[i + 4]) * (1.f / 16.f) + (raw[i + 1] + raw[i + 3]) * (4.f / 16.f) +
              raw[i + 2] * (6.f / 16.f);
  const float maximum = *std::max_element(hist.begin(), hist.end());
  if (!(maximum > 0.f)) return;
  std::vector<std::pair<float, float>> peaks;  // (strength, angle)
  for (int i = 0; i < kOrientationBins; ++i) {
    const float left = hist[(i + kOrientationBins - 1) % kOrientationBins];
    const float right = hist[(i + 1) % kOrientationBins];
    if (hist[i] > left && hist[i] > right && hist[i] >= kPeakRatio * maximum) {
      float bin = static_cast<float>(i) + 0.5f * (left - right) / (left - 2.f * hist[i] + right);
      if (bin < 0.f) bin += kOrientationBins;
      if (bin >= kOrientationBins) bin -= kOrientationBins;
      peaks.emplace_back(hist[i], bin * (kTwoPi / kOrientationBins));
    }
  }
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& peak : peaks) {
    if (max_orientations > 0 && static_cast<int>(out.size()) >= max_orientations) break;
    out.push_back(peak.second);
  }
}

void PatchSift::describe(const ScaleSpace& space, float x, float y, float sigma, float angle_rad,
                         float* out) {
  std::fill_n(out, kCells * kCells * kBins, 0.f);
  if (space.empty() || !(sigma > 0.f)) return;
  const int inner = (kCells + 1) * samples_per_cell_;
  const int side = inner + 2;
  const LevelFrame f = frameOn(space, x, y, sigma * kCellWidth / samples_per_cell_);
  const float ca = std::cos(angle_rad) * f.spacing;
  const float sa = std::sin(angle_rad) * f.spacing;
  grid_.resize(static_cast<std::size_t>(side) * side);
  const float half = 0.5f * static_cast<float>(side - 1);
  for (int r = 0; r < side; ++r) {
    const float v = static_cast<float>(r) - half;
    for (int c = 0; c < side; ++c) {
      const float u = static_cast<float>(c) - half;
      grid_[r * side + c] = sampleBilinear(*f.image, f.x + ca * u - sa * v, f.y + sa * u + ca * v);
    }
  }
  const std::size_t n = static_cast<std::size_t>(inner) * inner;
  gx_.resize(n);
  gy_.resize(n);
  angle_.resize(n);
  magnitude_.resize(n);
  for (int r = 0; r < inner; ++r) {
    for (int c = 0; c < inner; ++c) {
      const int g = (r + 1) * side + (c + 1);
      gx_[r * inner + c] = grid_[g + 1] - grid_[g - 1];
      gy_[r * inner + c] = grid_[g + side] - grid_[g - side];
    }
  }
  cv::hal::fastAtan32f(gy_.data(), gx_.data(), angle_.data(), static_cast<int>(n), true);
  cv::hal::magnitude32f(gx_.data(), gy_.data(), magnitude_.data(), static_cast<int>(n));
  // Trilinear interpolation into (cells + 2)^2 x (bins + 2), as OpenCV's calcSIFTDescriptor.
  constexpr int kRowStride = (kCells + 2) * (kBins + 2);
  std::array<float, static_cast<std::size_t>((kCells + 2) * (kCells + 2) * (kBins + 2))> hist{};
  for (std::size_t i = 0; i < n; ++i) {
    const float rbin = des_rbin_[i];
    const float cbin = des_cbin_[i];
    float obin = angle_[i] * (kBins / 360.f);
    const float mag = magnitude_[i] * des_w_[i];
    const int r0 = static_cast<int>(std::floor(rbin));
    const int c0 = static_cast<int>(std::floor(cbin));
    int o0 = static_cast<int>(std::floor(obin));
    const float dr = rbin - static_cast<float>(r0);
    const float dc = cbin - static_cast<float>(c0);
    obin -= static_cast<float>(o0);
    if (o0 < 0) o0 += kBins;
    if (o0 >= kBins) o0 -= kBins;
    const float v_r1 = mag * dr, v_r0 = mag - v_r1;
    const float v_rc11 = v_r1 * dc, v_rc10 = v_r1 - v_rc11;
    const float v_rc01 = v_r0 * dc, v_rc00 = v_r0 - v_rc01;
    const float v_rco111 = v_rc11 * obin, v_rco110 = v_rc11 - v_rco111;
    const float v_rco101 = v_rc10 * obin, v_rco100 = v_rc10 - v_rco101;
    const float v_rco011 = v_rc01 * obin, v_rco010 = v_rc01 - v_rco011;
    const float v_rco001 = v_rc00 * obin, v_rco000 = v_rc00 - v_rco001;
    const int idx = ((r0 + 1) * (kCells + 2) + c0 + 1) * (kBins + 2) + o0;
    hist[idx] += v_rco000;
    hist[idx + 1] += v_rco001;
    hist[idx + (kBins + 2)] += v_rco010;
    hist[idx + (kBins + 3)] += v_rco011;
    hist[idx + kRowStride] += v_rco100;
    hist[idx + kRowStride + 1] += v_rco101;
    hist[idx + kRowStride + (kBins + 2)] += v_rco110;
    hist[idx + kRowStride + (kBins + 3)] += v_rco111;
  }
  // Wrap the orientation bins and drop the outer cells.
  for (int r = 0; r < kCells; ++r) {
    for (int c = 0; c < kCells; ++c) {
      const int idx = ((r + 1) * (kCells + 2) + (c + 1)) * (kBins + 2);
      hist[idx] += hist[idx + kBins];
      hist[idx + 1] += hist[idx + kBins + 1];
      for (int k = 0; k < kBins; ++k) out[(r * kCells + c) * kBins + k] = hist[idx + k];
    }
  }
  constexpr int kLength = kCells * kCells * kBins;
  float norm2 = 0.f;
  for (int k = 0; k < kLength; ++k) norm2 += out[k] * out[k];
  const float threshold = std::sqrt(norm2) * kClip;
  norm2 = 0.f;
  for (int k = 0; k < kLength; ++k) {
    out[k] = std::min(out[k], threshold);
    norm2 += out[k] * out[k];
  }
  const float scale = 512.f / std::max(std::sqrt(norm2), 1.1920929e-07f);
  for (int k = 0; k < kLength; ++k)
    out[k] = static_cast<float>(cv::saturate_cast<unsigned char>(out[k] * scale));
}

}  // namespace cuefusion::features
