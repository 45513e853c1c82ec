#pragma once
#include <opencv2/core.hpp>

#include "Sim2D/Simulator.h"

namespace cuefusion::sim2d {

/// A top-down picture of the run: carpet, lines, goals, walls, boxes, target zones, every
/// robot's trajectory in its team colour (start dot, final footprint) and each collision as
/// a yellow cross.
cv::Mat drawTopDown(const Simulator& sim, double pixels_per_m = 80.0);

/// Where a field point lands in drawTopDown's picture (for drawing more on top of it).
cv::Point topDownPixel(const Simulator& sim, const Eigen::Vector2d& field_m,
                       double pixels_per_m = 80.0);

}  // namespace cuefusion::sim2d
