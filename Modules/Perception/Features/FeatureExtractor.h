#pragma once
#include <memory>
#include <string>

#include "Modules/Perception/Features/FeatureSet.h"

namespace cuefusion::features {

/// Turns a grey image into local features; one object per robot (keeps buffers, not shared).
class FeatureExtractor {
 public:
  virtual ~FeatureExtractor() = default;
  /// Features of an 8-bit grey image (CV_8UC1); an empty or other-typed image gives none.
  virtual FeatureSet extract(const cv::Mat& grey) = 0;
  /// Which extractor this is ("mser_sift", "dog_sift"): stored in databases built with it.
  [[nodiscard]] virtual std::string kind() const = 0;
  /// The extractor's parameters as YAML (stored in databases so mismatches are caught).
  [[nodiscard]] virtual std::string parametersYaml() const = 0;
};

}  // namespace cuefusion::features
