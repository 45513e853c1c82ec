#pragma once
// The per-pixel part of a frame: every pixel's ray meets the room box (floor with carpet,
// walls, ceiling) and takes that surface's texel. Rays are built incrementally along a row
// (one multiply-add per component, no trigonometry) and textures are mip-mapped.

#include <opencv2/core.hpp>

#include "Sim2D/Camera/CameraProjector.h"
#include "Sim2D/Camera/Surroundings.h"

namespace cuefusion::sim2d {

/// Fills every pixel of `bgr` (CV_8UC3, the view's size) with the room seen by the camera, and
/// `class_mask` (CV_8U) if given with field_green on the carpet and background elsewhere.
void rasterizeBackground(const Surroundings& room, const CameraProjector& camera, cv::Mat& bgr,
                         cv::Mat* class_mask);

}  // namespace cuefusion::sim2d
