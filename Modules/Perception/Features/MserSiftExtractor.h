#pragma once
// MSER-SIFT (paper section 3.2): MSER ellipses -> DoG-equivalent scale sigma (Eq. 2) ->
// orientation from the gradient histogram -> 128-d SIFT descriptor from a local patch.

#include <string>
#include <vector>

#include "Modules/Perception/Features/FeatureExtractor.h"
#include "Modules/Perception/Features/Mser.h"
#include "Modules/Perception/Features/PatchSift.h"
#include "Modules/Perception/Features/ScaleSpace.h"

namespace cuefusion::features {

/// How an MSER ellipse's 1-sigma semi-axes (a, b) become a SIFT scale (paper Eq. 2).
enum class SigmaOption {
  k_sqrt,   ///< sigma = K * sqrt(a^2 + b^2) = K * sqrt(cxx + cyy)
  max_axis  ///< sigma = max(a, b)
};

/// "k_sqrt" or "max_axis"; anything else throws cuefusion::Error naming the value.
SigmaOption parseSigmaOption(const std::string& text);
/// The text form of an option (inverse of parseSigmaOption).
std::string toString(SigmaOption option);
/// SIFT scale of a region for the chosen option (K is used by k_sqrt only, as in the paper).
double sigmaOfRegion(const MserRegion& region, SigmaOption option, double k);

/// Parameters of the MSER-SIFT extractor.
struct MserSiftParameters {
  MserParameters mser;
  std::string sigma_option = "k_sqrt";  ///< "k_sqrt" or "max_axis"
  double k = 1.3;                       ///< paper: 1.3
  double min_sigma_px = 1.0;            ///< regions with a smaller sigma are skipped
  double max_sigma_px = 120.0;          ///< ... and with a larger one (guards huge windows)
  int max_orientations = 2;             ///< descriptors per region (0: one per peak)
  int samples_per_cell = 4;             ///< descriptor patch resolution
  template <class V>
  void visit(V& v) {
    v("mser", mser);
    v("sigma_option", sigma_option);
    v("k", k);
    v("min_sigma_px", min_sigma_px);
    v("max_sigma_px", max_sigma_px);
    v("max_orientations", max_orientations);
    v("samples_per_cell", samples_per_cell);
  }
};

/// The MSER-SIFT feature extractor; KeyPoint.class_id is the index of the MSER region.
class MserSiftExtractor : public FeatureExtractor {
 public:
  /// Throws cuefusion::Error for an invalid sigma_option or non-positive k.
  explicit MserSiftExtractor(MserSiftParameters parameters = {});
  FeatureSet extract(const cv::Mat& grey) override;
  [[nodiscard]] std::string kind() const override { return "mser_sift"; }
  [[nodiscard]] std::string parametersYaml() const override;
  [[nodiscard]] const MserSiftParameters& parameters() const { return params_; }
  /// The regions of the last extract() call (for drawing and tests).
  [[nodiscard]] const std::vector<MserRegion>& lastRegions() const { return regions_; }

 private:
  MserSiftParameters params_;
  SigmaOption option_;
  MserDetector mser_;
  ScaleSpace space_;
  PatchSift sift_;
  std::vector<MserRegion> regions_;
  std::vector<float> angles_;
};

}  // namespace cuefusion::features
