#pragma once
// The scheme-VC colour map: a YUV -> ColorClass lookup table. Each channel is quantised to
// 6 bits (64 x 64 x 64 cells of 4 grey levels each): fine enough to separate the SPL
// colours, small enough (256 KiB) to commit and to stay in cache-friendly memory.

#include <array>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

#include "Representations/Perception/ColorClass.h"

namespace cuefusion {

/// YUV -> ColorClass lookup table with 64^3 cells (unknown where nothing was learned).
class ColorTable {
 public:
  static constexpr int kBitsPerChannel = 6;
  static constexpr int kCellsPerChannel = 1 << kBitsPerChannel;
  static constexpr int kCellCount = kCellsPerChannel * kCellsPerChannel * kCellsPerChannel;
  static constexpr int kShift = 8 - kBitsPerChannel;

  ColorTable() : cells_(kCellCount, ColorClass::unknown) {}

  /// The cell of a full-range (8-bit) YUV triple.
  static int cellOf(std::uint8_t y, std::uint8_t u, std::uint8_t v) {
    return ((y >> kShift) << (2 * kBitsPerChannel)) | ((u >> kShift) << kBitsPerChannel) |
           (v >> kShift);
  }
  [[nodiscard]] ColorClass classify(std::uint8_t y, std::uint8_t u, std::uint8_t v) const {
    return cells_[static_cast<std::size_t>(cellOf(y, u, v))];
  }
  [[nodiscard]] ColorClass cell(int index) const { return cells_[static_cast<std::size_t>(index)]; }
  void setCell(int index, ColorClass color) { cells_[static_cast<std::size_t>(index)] = color; }

  /// Labels every pixel of a CV_8UC3 YUV image (OpenCV's BGR2YUV layout) as CV_8U ColorClass.
  void classifyYuv(const cv::Mat& yuv, cv::Mat& labels) const;
  /// Converts a CV_8UC3 BGR image to YUV and labels it.
  void classifyBgr(const cv::Mat& bgr, cv::Mat& labels) const;

  /// Cells with a label other than unknown.
  [[nodiscard]] int labelledCells() const;
  /// Labelled cells per class.
  [[nodiscard]] std::array<int, static_cast<std::size_t>(ColorClass::count)> cellsPerClass() const;

  /// Writes the table (a one-line header, then one byte per cell).
  void save(const std::filesystem::path& file) const;
  /// Reads a table written by save(); throws cuefusion::Error naming the file and problem.
  static ColorTable load(const std::filesystem::path& file);

  friend bool operator==(const ColorTable&, const ColorTable&) = default;

 private:
  std::vector<ColorClass> cells_;
};

}  // namespace cuefusion
