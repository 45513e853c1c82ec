#pragma once
// Builds a FeatureObstacleDetector from a loaded database, checking that it was built by the
// extractor kind the module expects, with the extractor parameters stored in the database.

#include <yaml-cpp/yaml.h>
#include <memory>
#include <string>

#include "Framework/Error.h"
#include "Framework/Parameters.h"
#include "Modules/Perception/Features/FeatureObstacleDetector.h"
#include "Modules/Perception/Features/PerceptBuilding.h"

namespace cuefusion::features {

/// The detector for `database` using Extractor (constructed from ExtractorParameters read
/// from the database); throws cuefusion::Error naming `origin` on a kind or parameter mismatch.
template <class Extractor, class ExtractorParameters>
std::unique_ptr<FeatureObstacleDetector> makeDetector(DescriptorDatabase database,
                                                      const std::string& kind,
                                                      const std::string& origin,
                                                      const GroupingParameters& grouping) {
  if (database.kind != kind)
    throw Error(origin + ": a '" + database.kind + "' database where '" + kind + "' is needed");
  ExtractorParameters extraction;
  try {
    ParameterReader::read(YAML::Load(database.extractor_yaml), origin + " (extractor parameters)",
                          extraction);
  } catch (const YAML::Exception& e) {
    throw Error(origin + ": extractor parameters: " + e.what());
  }
  return std::make_unique<FeatureObstacleDetector>(std::make_unique<Extractor>(extraction),
                                                   std::move(database), grouping);
}

/// One cycle of a descriptor-database detector: a valid percept whatever the input.
void runDetector(FeatureObstacleDetector* detector, const CameraImage& image,
                 const CameraInfo& info, const CameraMatrix& camera, int threshold_override,
                 const LocationParameters& location, FeatureObstaclePercept& out,
                 DetectorCounters& counters);

}  // namespace cuefusion::features
