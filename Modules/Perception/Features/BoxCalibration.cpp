#include "Modules/Perception/Features/BoxCalibration.h"

#include <algorithm>

namespace cuefusion::features {

namespace {
double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  const double upper = *middle;
  const double lower = *std::max_element(values.begin(), middle);
  return 0.5 * (lower + upper);
}
}  // namespace

cv::Rect2d BoxCalibration::apply(const cv::Rect2d& group_box) const {
  const double height = group_box.height * height_ratio;
  const double width = group_box.width * width_ratio;
  const double cx = group_box.x + 0.5 * group_box.width + center_x_offset * group_box.width;
  const double bottom = group_box.y + 0.5 * group_box.height + bottom_offset * group_box.height;
  return {cx - 0.5 * width, bottom - height, width, height};
}

BoxCalibration learnBoxCalibration(const std::vector<BoxPair>& pairs) {
  BoxCalibration calibration;
  std::vector<double> heights, widths, centers, bottoms;
  for (const BoxPair& pair : pairs) {
    const cv::Rect2d& g = pair.group_box;
    const cv::Rect2d& t = pair.truth_box;
    if (!(g.width > 0.0) || !(g.height > 0.0) || !(t.width > 0.0) || !(t.height > 0.0)) continue;
    heights.push_back(t.height / g.height);
    widths.push_back(t.width / g.width);
    centers.push_back(((t.x + 0.5 * t.width) - (g.x + 0.5 * g.width)) / g.width);
    bottoms.push_back(((t.y + t.height) - (g.y + 0.5 * g.height)) / g.height);
  }
  if (heights.empty()) return calibration;
  calibration.height_ratio = median(heights);
  calibration.width_ratio = median(widths);
  calibration.center_x_offset = median(centers);
  calibration.bottom_offset = median(bottoms);
  calibration.samples = static_cast<int>(heights.size());
  return calibration;
}

}  // namespace cuefusion::features
