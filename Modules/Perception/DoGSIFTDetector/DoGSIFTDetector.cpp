#include "Modules/Perception/DoGSIFTDetector/DoGSIFTDetector.h"

#include <filesystem>
#include <iostream>

#include "Framework/ModuleRegistry.h"
#include "Modules/Perception/Features/DetectorFactory.h"
#include "Modules/Perception/Features/DogSiftExtractor.h"

namespace cuefusion {

void DoGSIFTDetector::start(const ModuleContext& context) {
  const auto file = context.paths.learned(params.database);
  if (!std::filesystem::exists(file)) {
    std::cerr << "DoGSIFTDetector: no database " << file.string()
              << " (run `cuefusion learn vision`); percepts stay empty\n";
    return;
  }
  setDatabase(features::DescriptorDatabase::load(file), file.string());
}

void DoGSIFTDetector::setDatabase(features::DescriptorDatabase database,
                                  const std::string& origin) {
  detector_ = features::makeDetector<features::DogSiftExtractor, features::DogSiftParameters>(
      std::move(database), "dog_sift", origin, params.grouping);
}

void DoGSIFTDetector::update(FeatureObstaclePercept& out) {
  features::runDetector(detector_.get(), *image, *info, *camera, params.match_threshold,
                        params.location, out, counters_);
}

CUEFUSION_MODULE(DoGSIFTDetector, "Perception")

}  // namespace cuefusion
