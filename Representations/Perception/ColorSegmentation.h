#pragma once
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "Framework/Representation.h"
#include "Representations/Perception/ColorClass.h"

namespace cuefusion {

/// A horizontal run of pixels of one colour class in one image row.
struct ColorRun {
  int y_px = 0;
  int x_begin_px = 0;  ///< first pixel of the run
  int x_end_px = 0;    ///< one past the last pixel
  ColorClass color = ColorClass::unknown;
  int region = -1;  ///< index into ColorSegmentation::regions, -1 if too small to keep
};

/// A 4-connected region of runs of one colour class.
struct ColorRegion {
  ColorClass color = ColorClass::unknown;
  int x_min_px = 0;  ///< bounding box, inclusive
  int y_min_px = 0;
  int x_max_px = 0;
  int y_max_px = 0;
  int pixel_count = 0;
  double centroid_x_px = 0.0;
  double centroid_y_px = 0.0;
};

/// Scheme VC's segmentation of this cycle's image through the learned colour map.
struct ColorSegmentation {
  bool valid = false;  ///< false when no usable image arrived (degraded output)
  int width_px = 0;
  int height_px = 0;
  cv::Mat labels;  ///< CV_8U, one ColorClass per pixel
  /// Per-channel (B, G, R) lighting correction estimated from the field (1: none estimated).
  cv::Vec3d illumination_factors_bgr{1.0, 1.0, 1.0};
  bool illumination_corrected = false;  ///< the labels come from the corrected image
  std::vector<ColorRun> runs;
  std::vector<ColorRegion> regions;
};

CUEFUSION_REPRESENTATION(ColorSegmentation);

}  // namespace cuefusion
