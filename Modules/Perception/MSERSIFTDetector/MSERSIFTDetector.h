#pragma once
#include "Modules/Perception/Features/DatabaseDetectorModule.h"
#include "Modules/Perception/Features/MserSiftExtractor.h"

namespace cuefusion {

/// What makes the shared database detector MSER-SIFT.
struct MserSiftDetectorTraits {
  using Extractor = features::MserSiftExtractor;
  using ExtractorParameters = features::MserSiftParameters;
  static constexpr const char* kind = "mser_sift";
  static constexpr const char* default_database = "mser_sift_database.bin";
  static constexpr const char* name = "MSERSIFTDetector";
};

using MSERSIFTDetectorParameters = features::DatabaseDetectorParameters;

/// Scheme VM (paper 3.2): MSER regions -> SIFT descriptors -> nearest neighbours in the
/// learned obstacle/background database -> groups with >= threshold obstacle matches, located
/// by their members' votes (docs/vision-features.md).
class MSERSIFTDetector : public features::DatabaseDetectorModule<MserSiftDetectorTraits> {};

}  // namespace cuefusion
