#pragma once
// Field-frame geometry to image pixels for one camera view, with polygons clipped against the
// near plane and a guard band around the image before projection (projecting a point just in
// front of the camera would otherwise give coordinates far outside any integer range).

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "Sim2D/Camera/RenderScene.h"

namespace cuefusion::sim2d {

/// Projects field-frame points of one CameraView exactly as projectToImage does.
class CameraProjector {
 public:
  /// Sub-pixel bits of the fixed-point coordinates handed to cv::fillConvexPoly.
  static constexpr int kShift = 4;
  static constexpr double kNearPlane_m = 0.01;

  explicit CameraProjector(const CameraView& view);

  [[nodiscard]] const CameraInfo& info() const { return info_; }
  [[nodiscard]] const Eigen::Isometry3d& cameraToField() const { return camera_to_field_; }
  [[nodiscard]] Eigen::Vector3d cameraPosition() const { return camera_to_field_.translation(); }
  [[nodiscard]] Eigen::Vector3d toCamera(const Eigen::Vector3d& field) const {
    return field_to_camera_ * field;
  }
  /// Pixel of a camera-frame point (Z > 0).
  [[nodiscard]] Eigen::Vector2d pixel(const Eigen::Vector3d& camera) const {
    return {info_.fx_px * camera.x() / camera.z() + info_.cx_px,
            info_.fy_px * camera.y() / camera.z() + info_.cy_px};
  }

  /// Clips a convex field-frame polygon to the view volume (near plane, guard band of one
  /// image size on each side) and writes its fixed-point pixel polygon; false if nothing is left.
  bool projectPolygon(std::span<const Eigen::Vector3d> field_points,
                      std::vector<cv::Point>& pixels) const;

  /// Clips a field-frame segment the same way; false if nothing is left.
  bool projectSegment(const Eigen::Vector3d& a_field, const Eigen::Vector3d& b_field,
                      cv::Point& a_px, cv::Point& b_px) const;

  /// The guard band's pixel bounds (inclusive), in whole pixels.
  [[nodiscard]] cv::Rect guardBand() const;

 private:
  struct Plane {
    Eigen::Vector3d normal;  ///< camera frame; inside where normal . p + offset >= 0
    double offset;
  };
  CameraInfo info_;
  Eigen::Isometry3d camera_to_field_;
  Eigen::Isometry3d field_to_camera_;
  std::vector<Plane> planes_;
  mutable std::vector<Eigen::Vector3d> clip_a_, clip_b_;  // scratch, reused between calls
};

}  // namespace cuefusion::sim2d
