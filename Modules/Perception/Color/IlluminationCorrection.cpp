#include "Modules/Perception/Color/IlluminationCorrection.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace cuefusion {

void applyIllumination(const cv::Mat& bgr, const cv::Vec3d& factors_bgr, cv::Mat& out) {
  cv::multiply(bgr, cv::Scalar(factors_bgr[0], factors_bgr[1], factors_bgr[2]), out);
}

std::string illuminationParameterProblem(const IlluminationCorrectionParameters& parameters) {
  if (parameters.reference_field_bgr.size() != 3)
    return "reference_field_bgr must hold three numbers (B, G, R), got " +
           std::to_string(parameters.reference_field_bgr.size());
  for (double value : parameters.reference_field_bgr)
    if (!(value > 0.0 && value <= 255.0))
      return "reference_field_bgr must lie in (0, 255], got " + std::to_string(value);
  if (!(parameters.max_correction >= 1.0))
    return "max_correction must be at least 1, got " + std::to_string(parameters.max_correction);
  return {};
}

IlluminationEstimate estimateIllumination(const IlluminationCorrectionParameters& parameters,
                                          const ColorTable& table, const cv::Mat& bgr) {
  IlluminationEstimate estimate;
  if (!parameters.enabled || !illuminationParameterProblem(parameters).empty() || bgr.empty() ||
      bgr.type() != CV_8UC3)
    return estimate;
  const int step = std::max(1, parameters.sample_step_px);
  cv::Mat sampled((bgr.rows + step - 1) / step, (bgr.cols + step - 1) / step, CV_8UC3);
  for (int r = 0; r < sampled.rows; ++r) {
    const auto* in = bgr.ptr<cv::Vec3b>(r * step);
    auto* out = sampled.ptr<cv::Vec3b>(r);
    for (int c = 0; c < sampled.cols; ++c) out[c] = in[static_cast<std::ptrdiff_t>(c) * step];
  }
  const double limit = parameters.max_correction;
  cv::Vec3d factors{1.0, 1.0, 1.0};
  cv::Mat corrected;
  cv::Mat labels;
  for (int pass = 0; pass < std::max(1, parameters.iterations); ++pass) {
    applyIllumination(sampled, factors, corrected);
    table.classifyBgr(corrected, labels);
    const cv::Mat field = labels == static_cast<std::uint8_t>(ColorClass::field_green);
    const int count = cv::countNonZero(field);
    estimate.field_fraction = static_cast<double>(count) / static_cast<double>(labels.total());
    if (estimate.field_fraction < parameters.min_field_fraction) {
      estimate.field_seen = false;
      return estimate;  // too little field (or none recognised) to measure the light by
    }
    estimate.field_seen = true;
    // The mean of the raw pixels the table calls field under this pass's factors.
    const cv::Scalar raw_mean = cv::mean(sampled, field);
    const cv::Vec3d before = factors;
    for (int k = 0; k < 3; ++k) {
      if (raw_mean[k] <= 0.0) continue;  // a black channel: nothing to scale by
      factors[k] =
          std::clamp(parameters.reference_field_bgr[static_cast<std::size_t>(k)] / raw_mean[k],
                     1.0 / limit, limit);
    }
    // The same factors relabel the same pixels: every further pass would repeat this one.
    if (factors == before) break;
  }
  estimate.factors_bgr = factors;
  for (int k = 0; k < 3; ++k)
    estimate.applied = estimate.applied || std::abs(factors[k] - 1.0) > parameters.min_correction;
  return estimate;
}

}  // namespace cuefusion
