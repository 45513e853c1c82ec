#pragma once
#include <memory>
#include <string>

#include "Framework/Module.h"
#include "Modules/Perception/Features/FernClassifier.h"
#include "Modules/Perception/Features/PerceptBuilding.h"
#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/FeatureObstaclePercept.h"

namespace cuefusion {

/// Parameters of FernDetector (the classifier's own are stored in the learned model).
struct FernDetectorParameters {
  std::string model = "fern_model.bin";  ///< in Config/Learned/
  int match_threshold = 0;               ///< 0: the threshold learned with the model
  /// Distance and bearing of a group; ferns store no votes, so the calibrated box is used.
  features::LocationParameters location{.require_votes = false};
  template <class V>
  void visit(V& v) {
    v("model", model);
    v("match_threshold", match_threshold);
    v("location", location);
  }
};

/// The paper's FERN baseline: FAST keypoints labelled by random ferns, grouped like VM.
class FernDetector : public Module<FernDetectorParameters> {
 public:
  Requires<CameraImage> image{this};
  Requires<CameraInfo> info{this};
  Requires<CameraMatrix> camera{this};
  Provides<FeatureObstaclePercept> percept{this};

  /// Loads the model; missing: empty percepts (counted); corrupt: throws cuefusion::Error.
  void start(const ModuleContext& context) override;
  void update(FeatureObstaclePercept& out);
  /// Uses a trained classifier directly (tests, tools).
  void setClassifier(features::FernClassifier classifier);
  [[nodiscard]] const features::DetectorCounters& counters() const { return counters_; }

 private:
  std::unique_ptr<features::FernClassifier> classifier_;
  features::DetectorCounters counters_;
};

}  // namespace cuefusion
