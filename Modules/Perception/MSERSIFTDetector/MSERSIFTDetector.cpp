#include "Modules/Perception/MSERSIFTDetector/MSERSIFTDetector.h"

#include <filesystem>
#include <iostream>

#include "Framework/ModuleRegistry.h"
#include "Modules/Perception/Features/DetectorFactory.h"
#include "Modules/Perception/Features/MserSiftExtractor.h"

namespace cuefusion {

void MSERSIFTDetector::start(const ModuleContext& context) {
  const auto file = context.paths.learned(params.database);
  if (!std::filesystem::exists(file)) {
    std::cerr << "MSERSIFTDetector: no database " << file.string()
              << " (run `cuefusion learn vision`); percepts stay empty\n";
    return;
  }
  setDatabase(features::DescriptorDatabase::load(file), file.string());
}

void MSERSIFTDetector::setDatabase(features::DescriptorDatabase database,
                                   const std::string& origin) {
  detector_ = features::makeDetector<features::MserSiftExtractor, features::MserSiftParameters>(
      std::move(database), "mser_sift", origin, params.grouping);
}

void MSERSIFTDetector::update(FeatureObstaclePercept& out) {
  features::runDetector(detector_.get(), *image, *info, *camera, params.match_threshold,
                        params.location, out, counters_);
}

CUEFUSION_MODULE(MSERSIFTDetector, "Perception")

}  // namespace cuefusion
