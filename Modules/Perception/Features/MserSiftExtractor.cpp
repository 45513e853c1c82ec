#include "Modules/Perception/Features/MserSiftExtractor.h"

#include <cmath>
#include <numbers>

#include "Framework/Error.h"
#include "Framework/Parameters.h"

namespace cuefusion::features {

SigmaOption parseSigmaOption(const std::string& text) {
  if (text == "k_sqrt") return SigmaOption::k_sqrt;
  if (text == "max_axis") return SigmaOption::max_axis;
  throw Error("sigma_option must be 'k_sqrt' or 'max_axis', got '" + text + "'");
}

std::string toString(SigmaOption option) {
  return option == SigmaOption::k_sqrt ? "k_sqrt" : "max_axis";
}

double sigmaOfRegion(const MserRegion& region, SigmaOption option, double k) {
  if (option == SigmaOption::k_sqrt) return k * std::sqrt(std::max(0.0, region.cxx + region.cyy));
  return std::max(region.a, region.b);
}

MserSiftExtractor::MserSiftExtractor(MserSiftParameters parameters)
    : params_(std::move(parameters)),
      option_(parseSigmaOption(params_.sigma_option)),
      mser_(params_.mser),
      sift_(params_.samples_per_cell) {
  if (!(params_.k > 0.0)) throw Error("k must be positive, got " + std::to_string(params_.k));
}

std::string MserSiftExtractor::parametersYaml() const {
  MserSiftParameters copy = params_;
  return ParameterWriter::toYaml(copy);
}

FeatureSet MserSiftExtractor::extract(const cv::Mat& grey) {
  FeatureSet features;
  regions_.clear();
  if (grey.empty() || grey.type() != CV_8UC1) return features;
  regions_ = mser_.detect(grey);
  space_.build(grey);
  features.descriptors.create(
      static_cast<int>(regions_.size()) * std::max(1, params_.max_orientations),
      kSiftDescriptorLength, CV_32F);
  int rows = 0;
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    const MserRegion& region = regions_[i];
    const double sigma = sigmaOfRegion(region, option_, params_.k);
    if (!std::isfinite(sigma) || sigma < params_.min_sigma_px || sigma > params_.max_sigma_px)
      continue;
    const auto x = static_cast<float>(region.x);
    const auto y = static_cast<float>(region.y);
    const auto s = static_cast<float>(sigma);
    sift_.orientations(space_, x, y, s, params_.max_orientations, angles_);
    for (const float angle : angles_) {
      if (rows == features.descriptors.rows) {
        cv::Mat grown(rows * 2 + 1, kSiftDescriptorLength, CV_32F);
        features.descriptors.rowRange(0, rows).copyTo(grown.rowRange(0, rows));
        features.descriptors = grown;
      }
      sift_.describe(space_, x, y, s, angle, features.descriptors.ptr<float>(rows));
      ++rows;
      const float degrees = angle * static_cast<float>(180.0 / std::numbers::pi);
      features.keypoints.emplace_back(x, y, 2.f * s, degrees,
                                      static_cast<float>(1.0 / (region.variation + 1e-3)), 0,
                                      static_cast<int>(i));
    }
  }
  features.descriptors = rows > 0 ? features.descriptors.rowRange(0, rows).clone() : cv::Mat();
  return features;
}

}  // namespace cuefusion::features
