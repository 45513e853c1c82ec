#pragma once
// Runs per row and 4-connected regions of a labelled image (CMVision-style: union-find over
// runs), written by hand because OpenCV's connectedComponents labels one binary mask at a
// time and would need one full pass per colour class; this is one pass for all classes.

#include <array>

#include "Representations/Perception/ColorSegmentation.h"

namespace cuefusion {

/// Which classes become runs and how small a region may be.
struct ColorSegmenterParameters {
  int min_region_pixels = 8;
  /// Classes turned into runs; the rest (field green, unknown, ...) are skipped.
  std::array<bool, static_cast<std::size_t>(ColorClass::count)> segmented{};
  ColorSegmenterParameters();
};

/// Fills runs and regions from out.labels (CV_8U ColorClass), keeping out.labels.
void segmentLabels(const ColorSegmenterParameters& parameters, ColorSegmentation& out);

}  // namespace cuefusion
