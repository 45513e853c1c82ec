#pragma once
// Draws projected geometry into a frame's layers at once: colour (flat-shaded), the colour
// class mask (if wanted) and the obstacle slot mask, and keeps each obstacle's image polygons
// so that its unoccluded footprint can be measured afterwards.

#include <opencv2/core.hpp>
#include <vector>

#include "Sim2D/Camera/CameraProjector.h"
#include "Sim2D/Camera/Solid.h"

namespace cuefusion::sim2d {

/// Paints into bgr (CV_8UC3), class mask (CV_8U, optional) and slot mask (CV_16S, -1 none).
class FramePainter {
 public:
  FramePainter(const CameraProjector& camera, cv::Mat& bgr, cv::Mat* class_mask, cv::Mat& slots,
               int obstacle_count);

  /// A polygon on a surface that is not an obstacle (lines, barriers): unshaded colour.
  void polygon(const std::vector<Eigen::Vector3d>& field_points, const cv::Vec3f& color_bgr,
               ColorClass color_class);
  /// The front faces of a solid with their decals; slot >= 0 marks an obstacle.
  void solid(const Solid& solid, int slot);
  /// A thin line (goal nets).
  void segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const cv::Vec3f& color_bgr,
               ColorClass color_class);
  /// A sphere resting on the ground (the ball), as a shaded disc.
  void sphere(const Eigen::Vector3d& center, double radius_m, const cv::Vec3f& color_bgr,
              ColorClass color_class);

  /// Every image polygon (fixed point, CameraProjector::kShift) drawn for an obstacle slot.
  [[nodiscard]] const std::vector<std::vector<cv::Point>>& polygonsOf(int slot) const {
    return obstacle_polygons_[static_cast<std::size_t>(slot)];
  }

 private:
  void fill(const std::vector<cv::Point>& pixels, const cv::Vec3f& color_bgr,
            ColorClass color_class, int slot);

  const CameraProjector& camera_;
  cv::Mat& bgr_;
  cv::Mat* class_mask_;
  cv::Mat& slots_;
  Eigen::Vector3d camera_position_;
  std::vector<std::vector<std::vector<cv::Point>>> obstacle_polygons_;
  std::vector<cv::Point> scratch_;
};

/// Brightness of a face with this outward normal under the hall's overhead lights.
double faceShade(const Eigen::Vector3d& normal);

}  // namespace cuefusion::sim2d
