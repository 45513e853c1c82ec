#pragma once
// Learns a ColorTable from pixels whose class is known (Sim2D's class masks or labelled
// images): counts per class per cell, argmax with a minimum count and purity, unknown
// elsewhere, then optional smoothing that fills empty cells from labelled neighbours.

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "Modules/Perception/Color/ColorTable.h"

namespace cuefusion {

/// How accumulated counts become labels.
struct ColorTableLearningParameters {
  int min_count = 3;             ///< fewer samples in a cell: unknown
  double min_purity = 0.6;       ///< best class's share of the cell's samples
  int smoothing_iterations = 2;  ///< passes filling empty cells from their 6 neighbours
  int min_neighbours = 2;        ///< labelled neighbours of one class needed to fill a cell
  template <class V>
  void visit(V& v) {
    v("min_count", min_count);
    v("min_purity", min_purity);
    v("smoothing_iterations", smoothing_iterations);
    v("min_neighbours", min_neighbours);
  }
};

/// Accumulates labelled pixels and produces the colour table.
class ColorTableLearner {
 public:
  static constexpr int kClasses = static_cast<int>(ColorClass::count);

  ColorTableLearner();

  /// Adds every pixel of a CV_8UC3 BGR image whose CV_8U class (ColorClass) is not unknown;
  /// pixels with out-of-range classes are skipped and counted. `step` subsamples both axes.
  void addBgr(const cv::Mat& bgr, const cv::Mat& classes, int step = 1);
  /// Adds one sample.
  void add(std::uint8_t y, std::uint8_t u, std::uint8_t v, ColorClass color);

  [[nodiscard]] long samples() const { return samples_; }
  [[nodiscard]] long skippedPixels() const { return skipped_; }
  [[nodiscard]] ColorTable learn(const ColorTableLearningParameters& parameters) const;

 private:
  std::vector<std::uint32_t> counts_;  ///< kCellCount x kClasses
  long samples_ = 0;
  long skipped_ = 0;
};

}  // namespace cuefusion
