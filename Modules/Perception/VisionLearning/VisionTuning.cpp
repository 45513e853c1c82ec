#include "Modules/Perception/VisionLearning/VisionTuning.h"

#include <algorithm>
#include <cmath>

#include "Modules/Perception/Features/ObstacleGeometry.h"

namespace cuefusion::vision {
namespace {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto i = static_cast<std::size_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  return values[i];
}

std::vector<ObstacleGroup> toObstacleGroups(const std::vector<features::FeatureGroup>& groups) {
  std::vector<ObstacleGroup> out;
  out.reserve(groups.size());
  for (const features::FeatureGroup& g : groups) out.push_back({g.box, g.matches()});
  return out;
}

/// The groups the rule's geometric check keeps (as SiftRecognizer::groups with a camera).
std::vector<ObstacleGroup> plausibleGroups(const std::vector<features::FeatureGroup>& groups,
                                           const features::MatchRule& rule,
                                           const ImageCamera& camera) {
  std::vector<ObstacleGroup> out;
  for (const features::FeatureGroup& g : groups)
    if (features::plausibleGroup(g, rule, camera.matrix, camera.info))
      out.push_back({g.box, g.matches()});
  return out;
}

/// Keeps the candidate when it is strictly better than the best so far.
template <class T>
void consider(const std::vector<ImageEvidence>& evidence, int max_threshold, const T& candidate,
              double& best_accuracy, T& best, int& best_threshold, Confusion& best_confusion) {
  const int t = bestThreshold(evidence, max_threshold);
  const Confusion c = confusionAt(evidence, t);
  if (c.accuracy() > best_accuracy + 1e-12) {
    best_accuracy = c.accuracy();
    best = candidate;
    best_threshold = t;
    best_confusion = c;
  }
}

}  // namespace

SiftTuning tuneSift(SiftRecognizer& recognizer, const std::vector<VisionSample>& validation,
                    int max_threshold, const SiftTuningGrid& grid,
                    const std::function<void(int, int)>& progress) {
  std::vector<features::FeatureDetection> detections;
  detections.reserve(validation.size());
  std::vector<ImageCamera> cameras;
  cameras.reserve(validation.size());
  for (const VisionSample& s : validation) cameras.push_back(cameraOf(s));
  std::vector<double> obstacle_distances;
  for (std::size_t i = 0; i < validation.size(); ++i) {
    detections.push_back(recognizer.detect(validation[i].bgr));
    for (const features::NearestPair& p : detections.back().nearest)
      if (std::isfinite(p.obstacle_distance)) obstacle_distances.push_back(p.obstacle_distance);
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(validation.size()));
  }
  std::vector<double> limits{0.0};
  for (double q : grid.distance_quantiles)
    limits.push_back(std::round(quantile(obstacle_distances, q)));
  SiftTuning result;
  double best_accuracy = -1.0;
  std::vector<ImageEvidence> evidence(validation.size());
  for (double tolerance : grid.vote_tolerances)
    for (double ratio : grid.ratios)
      for (double limit : limits) {
        const features::MatchRule rule{ratio, limit, tolerance, 0.0};
        for (std::size_t i = 0; i < validation.size(); ++i)
          features::labelAndGroup(detections[i], recognizer.database(), rule,
                                  recognizer.grouping());
        // The geometric check only filters the groups: one labelling serves all its values.
        for (double disagreement : grid.distance_disagreements) {
          features::MatchRule checked = rule;
          checked.max_distance_disagreement = disagreement;
          for (std::size_t i = 0; i < validation.size(); ++i)
            evidence[i] = evidenceOf(
                disagreement > 0.0 ? plausibleGroups(detections[i].groups, checked, cameras[i])
                                   : toObstacleGroups(detections[i].groups),
                validation[i]);
          ++result.candidates;
          consider(evidence, max_threshold, checked, best_accuracy, result.rule, result.threshold,
                   result.validation);
        }
      }
  recognizer.setRule(result.rule);
  recognizer.setThreshold(result.threshold);
  return result;
}

FernTuning tuneFern(FernRecognizer& recognizer, const std::vector<VisionSample>& validation,
                    int max_threshold, const std::function<void(int, int)>& progress) {
  std::vector<features::FernDetection> detections;
  detections.reserve(validation.size());
  std::vector<double> positive;
  for (std::size_t i = 0; i < validation.size(); ++i) {
    detections.push_back(recognizer.detect(validation[i].bgr));
    for (float v : detections.back().log_odds)
      if (v > 0.f) positive.push_back(v);
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(validation.size()));
  }
  std::vector<double> decisions{0.0};
  for (double q : {0.25, 0.5, 0.65, 0.8, 0.9, 0.95})
    decisions.push_back(std::round(10.0 * quantile(positive, q)) / 10.0);
  const features::GroupingParameters grouping = recognizer.classifier().parameters().grouping;
  FernTuning result;
  double best_accuracy = -1.0;
  std::vector<ImageEvidence> evidence(validation.size());
  for (double decision : decisions) {
    for (std::size_t i = 0; i < validation.size(); ++i) {
      features::FernDetection& d = detections[i];
      for (std::size_t k = 0; k < d.labels.size(); ++k)
        d.labels[k] = d.log_odds[k] > decision ? features::FeatureLabel::obstacle
                                               : features::FeatureLabel::background;
      d.groups = features::groupObstacleFeatures(d.keypoints, d.labels, grouping);
      evidence[i] = evidenceOf(toObstacleGroups(d.groups), validation[i]);
    }
    consider(evidence, max_threshold, decision, best_accuracy, result.decision_log_odds,
             result.threshold, result.validation);
  }
  recognizer.setDecision(result.decision_log_odds, result.threshold);
  return result;
}

}  // namespace cuefusion::vision
