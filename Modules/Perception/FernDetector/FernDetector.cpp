#include "Modules/Perception/FernDetector/FernDetector.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void FernDetector::start(const ModuleContext& context) {
  const auto file = context.paths.learned(params.model);
  if (!std::filesystem::exists(file)) {
    std::cerr << "FernDetector: no model " << file.string()
              << " (run `cuefusion learn vision`); percepts stay empty\n";
    return;
  }
  setClassifier(features::FernClassifier::load(file));
}

void FernDetector::setClassifier(features::FernClassifier classifier) {
  classifier_ = std::make_unique<features::FernClassifier>(std::move(classifier));
}

void FernDetector::update(FeatureObstaclePercept& out) {
  ++counters_.frames;
  if (!classifier_ || classifier_->empty()) {
    ++counters_.missing_model;
    return;
  }
  const cv::Mat grey = features::usableGrey(*image, *info, counters_);
  if (grey.empty()) return;
  const features::FernDetection detection = classifier_->detect(grey, params.match_threshold);
  ++counters_.processed;
  out.image_processed = true;
  out.features = static_cast<int>(detection.keypoints.size());
  out.obstacle_matches = static_cast<int>(std::count(
      detection.labels.begin(), detection.labels.end(), features::FeatureLabel::obstacle));
  features::addObstacles(detection.groups, detection.threshold, classifier_->calibration(), *camera,
                         *info, params.location, out, counters_);
}

CUEFUSION_MODULE(FernDetector, "Perception")

}  // namespace cuefusion
