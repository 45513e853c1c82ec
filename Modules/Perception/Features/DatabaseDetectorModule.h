#pragma once
// What MSERSIFTDetector and DoGSIFTDetector share: a module that loads a learned descriptor
// database, builds the extractor the database was made with, and runs the shared classifier
// (FeatureObstacleDetector) on every camera frame. Each module is this template with its
// traits (extractor, database kind, default file, name for messages), in its own folder.

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "Framework/Module.h"
#include "Modules/Perception/Features/DescriptorDatabase.h"
#include "Modules/Perception/Features/DetectorFactory.h"
#include "Modules/Perception/Features/FeatureObstacleDetector.h"
#include "Modules/Perception/Features/PerceptBuilding.h"
#include "Representations/Infrastructure/CameraImage.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/FeatureObstaclePercept.h"

namespace cuefusion::features {

/// Parameters of a database detector (the extractor's own come from the learned database).
struct DatabaseDetectorParameters {
  std::string database;         ///< in Config/Learned/ (default from the module's traits)
  int match_threshold = 0;      ///< 0: the threshold learned with the database
  LocationParameters location;  ///< distance and bearing of a group
  GroupingParameters grouping;
  template <class V>
  void visit(V& v) {
    v("database", database);
    v("match_threshold", match_threshold);
    v("location", location);
    v("grouping", grouping);
  }
};

/// A descriptor-database detector module. Traits: Extractor, ExtractorParameters, and static
/// constexpr const char* kind (database kind), default_database, name.
template <class Traits>
class DatabaseDetectorModule : public Module<DatabaseDetectorParameters> {
 public:
  Requires<CameraImage> image{this};
  Requires<CameraInfo> info{this};
  Requires<CameraMatrix> camera{this};
  Provides<FeatureObstaclePercept> percept{this};

  DatabaseDetectorModule() { params.database = Traits::default_database; }

  /// Loads the database; a missing file degrades to empty percepts (counted), a corrupt or
  /// mismatched one throws cuefusion::Error naming the file.
  void start(const ModuleContext& context) override {
    const auto file = context.paths.learned(params.database);
    if (!std::filesystem::exists(file)) {
      std::cerr << Traits::name << ": no database " << file.string()
                << " (run `cuefusion learn vision`); percepts stay empty\n";
      return;
    }
    setDatabase(DescriptorDatabase::load(file), file.string());
  }

  void update(FeatureObstaclePercept& out) {
    runDetector(detector_.get(), *image, *info, *camera, params.match_threshold, params.location,
                out, counters_);
  }

  /// Uses a database directly (tests, tools); its extractor parameters are applied.
  void setDatabase(DescriptorDatabase database, const std::string& origin = "database") {
    detector_ = makeDetector<typename Traits::Extractor, typename Traits::ExtractorParameters>(
        std::move(database), Traits::kind, origin, params.grouping);
  }
  [[nodiscard]] const DetectorCounters& counters() const { return counters_; }

 private:
  std::unique_ptr<FeatureObstacleDetector> detector_;
  DetectorCounters counters_;
};

}  // namespace cuefusion::features
