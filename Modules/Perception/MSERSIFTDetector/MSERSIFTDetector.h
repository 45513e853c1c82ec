#pragma once
#include <memory>
#include <string>

#include "Framework/Module.h"
#include "Modules/Perception/Features/DescriptorDatabase.h"
#include "Modules/Perception/Features/FeatureObstacleDetector.h"
#include "Modules/Perception/Features/PerceptBuilding.h"
#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/FeatureObstaclePercept.h"

namespace cuefusion {

/// Parameters of MSERSIFTDetector (the extractor's own come from the learned database).
struct MSERSIFTDetectorParameters {
  std::string database = "mser_sift_database.bin";  ///< in Config/Learned/
  int match_threshold = 0;                          ///< 0: the threshold learned with the database
  features::LocationParameters location;            ///< distance and bearing of a group
  features::GroupingParameters grouping;
  template <class V>
  void visit(V& v) {
    v("database", database);
    v("match_threshold", match_threshold);
    v("location", location);
    v("grouping", grouping);
  }
};

/// Scheme VM (paper 3.2): MSER regions -> SIFT descriptors -> nearest neighbour in the
/// learned obstacle/background database -> groups with >= threshold obstacle matches.
class MSERSIFTDetector : public Module<MSERSIFTDetectorParameters> {
 public:
  Requires<CameraImage> image{this};
  Requires<CameraInfo> info{this};
  Requires<CameraMatrix> camera{this};
  Provides<FeatureObstaclePercept> percept{this};

  /// Loads the database; a missing file degrades to empty percepts (counted), a corrupt or
  /// mismatched one throws cuefusion::Error naming the file.
  void start(const ModuleContext& context) override;
  void update(FeatureObstaclePercept& out);
  /// Uses a database directly (tests, tools); its extractor parameters are applied.
  void setDatabase(features::DescriptorDatabase database, const std::string& origin = "database");
  [[nodiscard]] const features::DetectorCounters& counters() const { return counters_; }

 private:
  std::unique_ptr<features::FeatureObstacleDetector> detector_;
  features::DetectorCounters counters_;
};

}  // namespace cuefusion
