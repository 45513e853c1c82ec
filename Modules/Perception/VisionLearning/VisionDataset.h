#pragma once
// Rendered image sets for bootstrap learning and the vision experiments (paper 4.1-4.3): a
// camera robot at random poses in Sim2D rooms, obstacle robots at known places, frames with
// ground-truth robot boxes (the known positions projected into the image) and class masks.

#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/Camera/RenderScene.h"

namespace cuefusion::vision {

/// One rendered image and what is known about it.
struct VisionSample {
  cv::Mat bgr;                              ///< CV_8UC3
  cv::Mat class_mask;                       ///< CV_8U ColorClass per pixel (when requested)
  std::vector<cv::Rect> robot_boxes;        ///< every robot with visible pixels
  std::vector<GroundTruthObstacle> robots;  ///< their truth (robot frame), as robot_boxes
  std::vector<cv::Rect> target_boxes;       ///< robots at least min_visible_fraction visible
  std::vector<double> target_distances_m;
  bool has_obstacle = false;  ///< at least one target robot
  sim2d::CameraView view;
  int room = 0;  ///< which generated room (scene variant) it shows
};

/// Which images to render.
struct DatasetSpec {
  std::string name = "set";  ///< progress output
  int with_obstacles = 30;
  int without_obstacles = 30;
  std::uint64_t seed = 1;    ///< scenes, poses and noise; different seeds never share rooms
  int images_per_room = 10;  ///< robots and camera move within one room, then a new room
  bool masks = false;        ///< render class masks (colour-map learning)
  int width_px = 640;
  int height_px = 480;
  double min_visible_fraction = 0.5;  ///< a robot counts as an obstacle in the image
  int min_box_height_px = 16;
  double min_distance_m = 0.6;
  double max_distance_m = 4.0;  ///< VM is reliable to about 4 m (paper)
};

/// Renders the set deterministically for spec.seed: positives first, then negatives.
/// progress(done, total) is called after each image (may be empty).
std::vector<VisionSample> renderDataset(const DatasetSpec& spec,
                                        const std::function<void(int, int)>& progress = {});

}  // namespace cuefusion::vision
