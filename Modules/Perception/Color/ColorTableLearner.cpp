#include "Modules/Perception/Color/ColorTableLearner.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace cuefusion {
namespace {
constexpr int kN = ColorTable::kCellsPerChannel;
}

ColorTableLearner::ColorTableLearner()
    : counts_(static_cast<std::size_t>(ColorTable::kCellCount) * kClasses, 0) {}

void ColorTableLearner::add(std::uint8_t y, std::uint8_t u, std::uint8_t v, ColorClass color) {
  const auto c = static_cast<int>(color);
  if (c <= 0 || c >= kClasses) {
    ++skipped_;
    return;
  }
  ++counts_[static_cast<std::size_t>(ColorTable::cellOf(y, u, v)) * kClasses +
            static_cast<std::size_t>(c)];
  ++samples_;
}

void ColorTableLearner::addBgr(const cv::Mat& bgr, const cv::Mat& classes, int step) {
  CV_Assert(bgr.type() == CV_8UC3 && classes.type() == CV_8U && bgr.size() == classes.size());
  step = std::max(1, step);
  cv::Mat yuv;
  cv::cvtColor(bgr, yuv, cv::COLOR_BGR2YUV);
  for (int r = 0; r < yuv.rows; r += step) {
    const auto* p = yuv.ptr<cv::Vec3b>(r);
    const auto* k = classes.ptr<std::uint8_t>(r);
    for (int c = 0; c < yuv.cols; c += step) {
      if (k[c] == static_cast<std::uint8_t>(ColorClass::unknown)) continue;
      add(p[c][0], p[c][1], p[c][2], static_cast<ColorClass>(k[c]));
    }
  }
}

ColorTable ColorTableLearner::learn(const ColorTableLearningParameters& parameters) const {
  ColorTable table;
  std::vector<bool> sampled(ColorTable::kCellCount, false);
  for (int cell = 0; cell < ColorTable::kCellCount; ++cell) {
    const std::uint32_t* n = &counts_[static_cast<std::size_t>(cell) * kClasses];
    std::uint32_t total = 0;
    int best = 0;
    for (int c = 1; c < kClasses; ++c) {
      total += n[c];
      if (n[c] > n[best]) best = c;  // ties keep the lower class: deterministic
    }
    sampled[static_cast<std::size_t>(cell)] = total > 0;
    if (best == 0 || static_cast<int>(n[best]) < parameters.min_count) continue;
    if (static_cast<double>(n[best]) < parameters.min_purity * static_cast<double>(total)) continue;
    table.setCell(cell, static_cast<ColorClass>(best));
  }
  // Smoothing: a cell no sample fell into takes the majority label of its six face
  // neighbours (from the previous pass, so the result does not depend on visiting order).
  // Cells that had samples but no clear winner stay unknown: they are genuinely ambiguous.
  for (int pass = 0; pass < parameters.smoothing_iterations; ++pass) {
    const ColorTable before = table;
    for (int y = 0; y < kN; ++y)
      for (int u = 0; u < kN; ++u)
        for (int v = 0; v < kN; ++v) {
          const int cell = (y * kN + u) * kN + v;
          if (sampled[static_cast<std::size_t>(cell)] || before.cell(cell) != ColorClass::unknown)
            continue;
          std::array<int, kClasses> votes{};
          auto vote = [&](int yy, int uu, int vv) {
            if (yy < 0 || uu < 0 || vv < 0 || yy >= kN || uu >= kN || vv >= kN) return;
            ++votes[static_cast<std::size_t>(before.cell((yy * kN + uu) * kN + vv))];
          };
          vote(y - 1, u, v);
          vote(y + 1, u, v);
          vote(y, u - 1, v);
          vote(y, u + 1, v);
          vote(y, u, v - 1);
          vote(y, u, v + 1);
          int best = 1;
          for (int c = 2; c < kClasses; ++c)
            if (votes[static_cast<std::size_t>(c)] > votes[static_cast<std::size_t>(best)])
              best = c;
          if (votes[static_cast<std::size_t>(best)] >= std::max(1, parameters.min_neighbours))
            table.setCell(cell, static_cast<ColorClass>(best));
        }
  }
  return table;
}

}  // namespace cuefusion
