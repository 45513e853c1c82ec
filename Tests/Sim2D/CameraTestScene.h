#pragma once
// Shared set-up of the camera renderer tests: a noise-free field scene seen by robot 0.

#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "Framework/Math/Pose2DMath.h"
#include "Sim2D/Camera/CameraRenderer.h"

namespace cuefusion::sim2d::testing {

inline RenderScene quietScene() {
  RenderScene scene;
  scene.lighting.noise_sigma = 0.0;
  scene.background_seed = 11;
  return scene;
}

/// Robot 0's camera at `pose`, looking ahead and slightly down.
inline CameraView viewFrom(const Pose2D& pose, double pitch_rad = 0.1, int width = 640,
                           int height = 480, double yaw_rad = 0.0) {
  CameraView view;
  view.robot_id = 0;
  view.robot_pose = pose;
  view.head_pitch_rad = pitch_rad;
  view.head_yaw_rad = yaw_rad;
  view.info = makeCameraInfo(width, height, 58.0 * std::numbers::pi / 180.0);
  return view;
}

inline RenderRobot robotAt(int id, const Pose2D& viewer, const Eigen::Vector2d& relative_m,
                           double relative_heading_rad, TeamColor team = TeamColor::red) {
  RenderRobot robot;
  robot.id = id;
  robot.team = team;
  robot.pose.translation_m = transformPoint(viewer, relative_m);
  robot.pose.rotation_rad = normalizeAngle(viewer.rotation_rad + relative_heading_rad);
  return robot;
}

inline const GroundTruthObstacle* findVisible(const RenderedFrame& frame, int id) {
  for (const auto& v : frame.visible) {
    if (v.id == id) return &v;
  }
  return nullptr;
}

/// Tight box and count of the pixels of `mask` equal to `value` (CV_32S or CV_8U).
struct MaskStats {
  int count = 0;
  cv::Rect box;
};

template <class T>
MaskStats maskStats(const cv::Mat& mask, T value) {
  MaskStats stats;
  int x0 = mask.cols, y0 = mask.rows, x1 = -1, y1 = -1;
  for (int r = 0; r < mask.rows; ++r) {
    for (int c = 0; c < mask.cols; ++c) {
      if (mask.at<T>(r, c) != value) continue;
      ++stats.count;
      x0 = std::min(x0, c);
      y0 = std::min(y0, r);
      x1 = std::max(x1, c);
      y1 = std::max(y1, r);
    }
  }
  if (stats.count > 0) stats.box = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  return stats;
}

}  // namespace cuefusion::sim2d::testing
