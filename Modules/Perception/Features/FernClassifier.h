#pragma once
// Random ferns (Özuysal, Calonder, Lepetit, Fua 2010) as the paper's FERN baseline: FAST
// keypoints; around each, N ferns of D binary intensity comparisons on the smoothed image
// patch; each fern's D bits index a leaf holding class counts, trained on many random
// affine views of every training patch; class posteriors with a Dirichlet prior; the
// naive-Bayes product over ferns labels each keypoint obstacle or background, and labelled
// keypoints are grouped like the SIFT features.

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

#include "Modules/Perception/Features/BoxCalibration.h"
#include "Modules/Perception/Features/DatabaseTraining.h"
#include "Modules/Perception/Features/FeatureGrouping.h"
#include "Modules/Perception/Features/FeatureLabel.h"

namespace cuefusion::features {

/// Parameters of the fern classifier (stored in its model file).
struct FernParameters {
  int ferns = 50;
  int depth = 10;           ///< binary tests per fern (2^depth leaves)
  int patch_size_px = 32;   ///< tests fall inside this square around the keypoint
  int max_keypoints = 200;  ///< strongest FAST corners per image
  int fast_threshold = 20;
  double smoothing_sigma_px = 1.5;  ///< tests compare pixels of the smoothed image
  /// Random affine views per training keypoint (+ identity): 5000 as in the authors' reference
  /// implementation (OpenCV 2.x legacy FernClassifier, DEFAULT_VIEWS).
  int training_views = 5000;
  double max_rotation_rad = 0.35;  ///< views rotate by up to this (robots stand upright)
  double min_scale = 0.6;
  double max_scale = 1.6;
  double max_shear = 0.15;
  double dirichlet_prior = 1.0;    ///< pseudo-count per leaf and class
  double decision_log_odds = 0.0;  ///< obstacle if the summed log-likelihood ratio exceeds it
  int background_margin_px = 8;
  int match_threshold = 5;  ///< obstacle keypoints that make a group an obstacle
  std::uint64_t seed = 1;   ///< draws the tests and the training views
  GroupingParameters grouping;
  template <class V>
  void visit(V& v) {
    v("ferns", ferns);
    v("depth", depth);
    v("patch_size_px", patch_size_px);
    v("max_keypoints", max_keypoints);
    v("fast_threshold", fast_threshold);
    v("smoothing_sigma_px", smoothing_sigma_px);
    v("training_views", training_views);
    v("max_rotation_rad", max_rotation_rad);
    v("min_scale", min_scale);
    v("max_scale", max_scale);
    v("max_shear", max_shear);
    v("dirichlet_prior", dirichlet_prior);
    v("decision_log_odds", decision_log_odds);
    v("background_margin_px", background_margin_px);
    v("match_threshold", match_threshold);
    v("seed", seed);
    v("grouping", grouping);
  }
};

/// Keypoints of one image and their fern labels.
struct FernDetection {
  std::vector<cv::KeyPoint> keypoints;  ///< size = patch_size_px / 2 (sigma = patch / 4)
  std::vector<FeatureLabel> labels;
  std::vector<float> log_odds;       ///< obstacle vs background, per keypoint
  std::vector<FeatureGroup> groups;  ///< obstacle groups, largest first
  int threshold = 0;
};

/// A trained (or untrained: empty()) two-class fern classifier.
class FernClassifier {
 public:
  /// Throws cuefusion::Error for parameters out of range (depth 1..16, ferns >= 1, ...).
  explicit FernClassifier(FernParameters parameters = {});
  [[nodiscard]] bool empty() const { return log_probability_.empty(); }
  [[nodiscard]] const FernParameters& parameters() const { return params_; }
  [[nodiscard]] const BoxCalibration& calibration() const { return calibration_; }

  /// Trains from labelled images (replaces any previous training); deterministic for the seed.
  void train(const std::vector<LabelledImage>& images, DatabaseTrainingReport* report = nullptr);
  /// Labels the keypoints of an 8-bit grey image; untrained: all background.
  FernDetection detect(const cv::Mat& grey, int threshold_override = 0);
  /// Sets decision_log_odds and match_threshold (tuned after training; no retraining needed).
  void setDecision(double decision_log_odds, int match_threshold);

  void save(const std::filesystem::path& file) const;
  /// Throws cuefusion::Error naming the file for a missing, corrupt or mismatched file.
  static FernClassifier load(const std::filesystem::path& file);

 private:
  void drawTests();
  void prepare(const cv::Mat& grey, std::vector<cv::KeyPoint>& keypoints);
  [[nodiscard]] float logOdds(const cv::KeyPoint& keypoint) const;

  FernParameters params_;
  std::vector<float> tests_;            ///< per fern and depth: x1, y1, x2, y2 offsets (pixels)
  std::vector<float> log_probability_;  ///< [fern][leaf][class]
  BoxCalibration calibration_;
  cv::Mat smoothed_;  ///< CV_32F, the current image
};

}  // namespace cuefusion::features
