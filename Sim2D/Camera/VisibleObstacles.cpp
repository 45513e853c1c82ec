#include "Sim2D/Camera/VisibleObstacles.h"

#include <algorithm>
#include <climits>
#include <opencv2/imgproc.hpp>

namespace cuefusion::sim2d {

SlotCoverage CoverageMeter::measure(const cv::Mat& slots, const FramePainter& painter, int slot) {
  SlotCoverage coverage;
  const auto& polygons = painter.polygonsOf(slot);
  if (polygons.empty()) return coverage;
  constexpr int shift = CameraProjector::kShift;
  int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;
  for (const auto& polygon : polygons) {
    for (const cv::Point& p : polygon) {
      x0 = std::min(x0, p.x >> shift);
      y0 = std::min(y0, p.y >> shift);
      x1 = std::max(x1, (p.x >> shift) + 1);
      y1 = std::max(y1, (p.y >> shift) + 1);
    }
  }
  // Visible pixels: the slot's label in the mask, inside the polygons' bounds.
  const cv::Rect bounds(cv::Point(x0 - 1, y0 - 1), cv::Point(x1 + 2, y1 + 2));
  const cv::Rect inside = bounds & cv::Rect(0, 0, slots.cols, slots.rows);
  int minx = INT_MAX, miny = INT_MAX, maxx = INT_MIN, maxy = INT_MIN;
  for (int r = inside.y; r < inside.y + inside.height; ++r) {
    const std::int16_t* row = slots.ptr<std::int16_t>(r);
    for (int c = inside.x; c < inside.x + inside.width; ++c) {
      if (row[c] != slot) continue;
      ++coverage.visible_pixels;
      minx = std::min(minx, c);
      maxx = std::max(maxx, c);
      miny = std::min(miny, r);
      maxy = std::max(maxy, r);
    }
  }
  if (coverage.visible_pixels == 0) return coverage;
  coverage.box = cv::Rect(minx, miny, maxx - minx + 1, maxy - miny + 1);
  // Unoccluded footprint: the same polygons, moved by whole pixels onto their own canvas.
  canvas_.create(bounds.height, bounds.width, CV_8U);
  canvas_.setTo(0);
  for (const auto& polygon : polygons) {
    shifted_.clear();
    for (const cv::Point& p : polygon) {
      shifted_.emplace_back(p.x - (bounds.x << shift), p.y - (bounds.y << shift));
    }
    cv::fillConvexPoly(canvas_, shifted_, cv::Scalar(1), cv::LINE_8, shift);
  }
  coverage.unoccluded_pixels = cv::countNonZero(canvas_);
  return coverage;
}

}  // namespace cuefusion::sim2d
