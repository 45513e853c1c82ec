#pragma once
// Tuning the classifiers' decisions on the validation set (paper 4.2: "the best value of this
// threshold is estimated by computing the classification accuracy over the validation set").
// Beyond the paper's match-count threshold: the SIFT classifiers' match rule (a distance-ratio
// margin between the nearest obstacle and background descriptors, and an absolute limit on the
// obstacle match distance) and FERN's log-odds decision are tuned jointly with the threshold.
// One extraction and nearest-neighbour pass per image serves every candidate.

#include <functional>
#include <vector>

#include "Modules/Perception/VisionLearning/VisionEvaluation.h"

namespace cuefusion::vision {

/// The tuned decision of a SIFT recogniser (MSER-SIFT or DoG-SIFT).
struct SiftTuning {
  features::MatchRule rule;
  int threshold = 1;
  Confusion validation;
  int candidates = 0;  ///< rules tried
};

/// The candidate rules: vote tolerance x ratio x (no limit, and the given quantiles of the
/// validation features' nearest-obstacle distances) x distance disagreement; the paper's rule
/// (1, none, off, off) first.
struct SiftTuningGrid {
  std::vector<double> ratios{1.0, 0.95, 0.9, 0.85, 0.8, 0.75, 0.7, 0.65, 0.6};
  std::vector<double> distance_quantiles{0.2, 0.35, 0.5, 0.65, 0.8};
  std::vector<double> vote_tolerances{0.0, 0.25, 0.5};  ///< 0: no spatial-consistency check
  /// MatchRule::max_distance_disagreement (0: no geometric plausibility in the decision; the
  /// module reports only groups within its location limit, 1.8, anyway).
  std::vector<double> distance_disagreements{0.0, 1.8, 1.5, 1.3, 1.2};
};

/// Tunes rule and threshold (in [1, max_threshold]) for the best balanced validation accuracy
/// (ties: the earlier candidate, so the paper's rule and smaller thresholds win), applies them
/// to the recogniser and returns them.
SiftTuning tuneSift(SiftRecognizer& recognizer, const std::vector<VisionSample>& validation,
                    int max_threshold = 15, const SiftTuningGrid& grid = {},
                    const std::function<void(int, int)>& progress = {});

/// The tuned decision of FERN.
struct FernTuning {
  double decision_log_odds = 0.0;
  int threshold = 1;
  Confusion validation;
};

/// Tunes FERN's decision log-odds (0, the model's default, and quantiles of the validation
/// keypoints' positive log-odds) with the threshold, applies them and returns them.
FernTuning tuneFern(FernRecognizer& recognizer, const std::vector<VisionSample>& validation,
                    int max_threshold = 15, const std::function<void(int, int)>& progress = {});

}  // namespace cuefusion::vision
