#pragma once
#include <opencv2/core.hpp>

#include "Framework/Representation.h"

namespace cuefusion {

/// The camera frame of this cycle; empty when none arrived.
struct CameraImage {
  cv::Mat bgr;          ///< CV_8UC3, width x height of CameraInfo
  double time_s = 0.0;  ///< capture time
};

CUEFUSION_REPRESENTATION(CameraImage);

}  // namespace cuefusion
