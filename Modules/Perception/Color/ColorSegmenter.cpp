#include "Modules/Perception/Color/ColorSegmenter.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace cuefusion {
namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

void unite(std::vector<int>& parent, int a, int b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a == b) return;
  // The smaller index becomes the root, so region order follows the first run: deterministic.
  if (a < b) {
    parent[static_cast<std::size_t>(b)] = a;
  } else {
    parent[static_cast<std::size_t>(a)] = b;
  }
}

}  // namespace

ColorSegmenterParameters::ColorSegmenterParameters() {
  segmented.fill(true);
  segmented[static_cast<std::size_t>(ColorClass::unknown)] = false;
  segmented[static_cast<std::size_t>(ColorClass::field_green)] = false;
  segmented[static_cast<std::size_t>(ColorClass::background)] = false;
}

void segmentLabels(const ColorSegmenterParameters& parameters, ColorSegmentation& out) {
  out.runs.clear();
  out.regions.clear();
  const cv::Mat& labels = out.labels;
  if (labels.empty() || labels.type() != CV_8U) return;
  out.width_px = labels.cols;
  out.height_px = labels.rows;
  std::vector<int> row_start(static_cast<std::size_t>(labels.rows) + 1, 0);
  for (int y = 0; y < labels.rows; ++y) {
    row_start[static_cast<std::size_t>(y)] = static_cast<int>(out.runs.size());
    const auto* p = labels.ptr<std::uint8_t>(y);
    int x = 0;
    while (x < labels.cols) {
      const std::uint8_t c = p[x];
      int end = x + 1;
      while (end < labels.cols && p[end] == c) ++end;
      if (c < parameters.segmented.size() && parameters.segmented[c])
        out.runs.push_back({y, x, end, static_cast<ColorClass>(c), -1});
      x = end;
    }
  }
  row_start[static_cast<std::size_t>(labels.rows)] = static_cast<int>(out.runs.size());

  std::vector<int> parent(out.runs.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int y = 1; y < labels.rows; ++y) {
    int a = row_start[static_cast<std::size_t>(y - 1)];
    const int a_end = row_start[static_cast<std::size_t>(y)];
    int b = a_end;
    const int b_end = row_start[static_cast<std::size_t>(y) + 1];
    while (a < a_end && b < b_end) {
      const ColorRun& above = out.runs[static_cast<std::size_t>(a)];
      const ColorRun& here = out.runs[static_cast<std::size_t>(b)];
      if (above.color == here.color && above.x_begin_px < here.x_end_px &&
          here.x_begin_px < above.x_end_px)
        unite(parent, a, b);
      if (above.x_end_px < here.x_end_px) {
        ++a;
      } else {
        ++b;
      }
    }
  }

  struct Accumulator {
    long count = 0;
    double sum_x = 0, sum_y = 0;
    int x_min = 0, y_min = 0, x_max = 0, y_max = 0;
    ColorClass color = ColorClass::unknown;
  };
  std::vector<int> root_slot(out.runs.size(), -1);
  std::vector<Accumulator> acc;
  std::vector<int> slot_of_run(out.runs.size(), -1);
  for (std::size_t i = 0; i < out.runs.size(); ++i) {
    const int root = findRoot(parent, static_cast<int>(i));
    int& slot = root_slot[static_cast<std::size_t>(root)];
    const ColorRun& run = out.runs[i];
    if (slot < 0) {
      slot = static_cast<int>(acc.size());
      acc.push_back({0, 0, 0, run.x_begin_px, run.y_px, run.x_end_px - 1, run.y_px, run.color});
    }
    Accumulator& a = acc[static_cast<std::size_t>(slot)];
    const int n = run.x_end_px - run.x_begin_px;
    a.count += n;
    // Sum of x over the run: n * (first + last) / 2.
    a.sum_x += 0.5 * n * (run.x_begin_px + run.x_end_px - 1);
    a.sum_y += static_cast<double>(n) * run.y_px;
    a.x_min = std::min(a.x_min, run.x_begin_px);
    a.x_max = std::max(a.x_max, run.x_end_px - 1);
    a.y_min = std::min(a.y_min, run.y_px);
    a.y_max = std::max(a.y_max, run.y_px);
    slot_of_run[i] = slot;
  }
  std::vector<int> region_of_slot(acc.size(), -1);
  for (std::size_t s = 0; s < acc.size(); ++s) {
    const Accumulator& a = acc[s];
    if (a.count < parameters.min_region_pixels) continue;
    region_of_slot[s] = static_cast<int>(out.regions.size());
    out.regions.push_back({a.color, a.x_min, a.y_min, a.x_max, a.y_max, static_cast<int>(a.count),
                           a.sum_x / static_cast<double>(a.count),
                           a.sum_y / static_cast<double>(a.count)});
  }
  for (std::size_t i = 0; i < out.runs.size(); ++i)
    out.runs[i].region = region_of_slot[static_cast<std::size_t>(slot_of_run[i])];
}

}  // namespace cuefusion
