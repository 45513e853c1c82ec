#pragma once
// The paper's SIFT baseline: OpenCV's full DoG detector and SIFT descriptors.

#include <opencv2/features2d.hpp>
#include <string>

#include "Modules/Perception/Features/FeatureExtractor.h"

namespace cuefusion::features {

/// Parameters of the DoG-SIFT extractor (cv::SIFT's own, same names).
struct DogSiftParameters {
  int nfeatures = 0;  ///< 0: all
  int n_octave_layers = 3;
  double contrast_threshold = 0.04;
  double edge_threshold = 10.0;
  double sigma = 1.6;
  template <class V>
  void visit(V& v) {
    v("nfeatures", nfeatures);
    v("n_octave_layers", n_octave_layers);
    v("contrast_threshold", contrast_threshold);
    v("edge_threshold", edge_threshold);
    v("sigma", sigma);
  }
};

/// cv::SIFT detect + compute on the whole image.
class DogSiftExtractor : public FeatureExtractor {
 public:
  explicit DogSiftExtractor(DogSiftParameters parameters = {});
  FeatureSet extract(const cv::Mat& grey) override;
  [[nodiscard]] std::string kind() const override { return "dog_sift"; }
  [[nodiscard]] std::string parametersYaml() const override;

 private:
  DogSiftParameters params_;
  cv::Ptr<cv::SIFT> sift_;
};

}  // namespace cuefusion::features
