#pragma once
#include "Modules/Perception/Features/DatabaseDetectorModule.h"
#include "Modules/Perception/Features/DogSiftExtractor.h"

namespace cuefusion {

/// What makes the shared database detector DoG-SIFT.
struct DogSiftDetectorTraits {
  using Extractor = features::DogSiftExtractor;
  using ExtractorParameters = features::DogSiftParameters;
  static constexpr const char* kind = "dog_sift";
  static constexpr const char* default_database = "dog_sift_database.bin";
  static constexpr const char* name = "DoGSIFTDetector";
};

using DoGSIFTDetectorParameters = features::DatabaseDetectorParameters;

/// The paper's SIFT baseline: OpenCV's full DoG detector and SIFT descriptors, with the same
/// database format and classifier as MSERSIFTDetector (its own learned database).
class DoGSIFTDetector : public features::DatabaseDetectorModule<DogSiftDetectorTraits> {};

}  // namespace cuefusion
