#include "Modules/Perception/Features/DogSiftExtractor.h"

#include "Framework/Parameters.h"

namespace cuefusion::features {

DogSiftExtractor::DogSiftExtractor(DogSiftParameters parameters)
    : params_(parameters),
      sift_(cv::SIFT::create(params_.nfeatures, params_.n_octave_layers, params_.contrast_threshold,
                             params_.edge_threshold, params_.sigma)) {}

std::string DogSiftExtractor::parametersYaml() const {
  DogSiftParameters copy = params_;
  return ParameterWriter::toYaml(copy);
}

FeatureSet DogSiftExtractor::extract(const cv::Mat& grey) {
  FeatureSet features;
  if (grey.empty() || grey.type() != CV_8UC1) return features;
  sift_->detectAndCompute(grey, cv::noArray(), features.keypoints, features.descriptors);
  if (features.keypoints.empty()) features.descriptors = cv::Mat();
  return features;
}

}  // namespace cuefusion::features
