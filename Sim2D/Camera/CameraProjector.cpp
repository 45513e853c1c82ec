#include "Sim2D/Camera/CameraProjector.h"

#include <cmath>

namespace cuefusion::sim2d {

namespace {

cv::Point toFixed(const Eigen::Vector2d& pixel) {
  constexpr double scale = 1 << CameraProjector::kShift;
  return {static_cast<int>(std::lround(pixel.x() * scale)),
          static_cast<int>(std::lround(pixel.y() * scale))};
}

}  // namespace

CameraProjector::CameraProjector(const CameraView& view) : info_(view.info) {
  Eigen::Isometry3d robot_to_field = Eigen::Isometry3d::Identity();
  robot_to_field.translate(
      Eigen::Vector3d(view.robot_pose.translation_m.x(), view.robot_pose.translation_m.y(), 0.0));
  robot_to_field.rotate(Eigen::AngleAxisd(view.robot_pose.rotation_rad, Eigen::Vector3d::UnitZ()));
  camera_to_field_ =
      robot_to_field * cameraToRobot(view.kinematics, view.head_yaw_rad, view.head_pitch_rad);
  field_to_camera_ = camera_to_field_.inverse();

  // u >= umin  <=>  fx X + (cx - umin) Z >= 0, and likewise for the other three sides.
  const double gx = info_.width_px;
  const double gy = info_.height_px;
  const double umin = -gx;
  const double umax = info_.width_px - 1 + gx;
  const double vmin = -gy;
  const double vmax = info_.height_px - 1 + gy;
  planes_ = {
      {{0, 0, 1}, -kNearPlane_m},
      {{info_.fx_px, 0, info_.cx_px - umin}, 0},
      {{-info_.fx_px, 0, umax - info_.cx_px}, 0},
      {{0, info_.fy_px, info_.cy_px - vmin}, 0},
      {{0, -info_.fy_px, vmax - info_.cy_px}, 0},
  };
}

cv::Rect CameraProjector::guardBand() const {
  return {-info_.width_px, -info_.height_px, 3 * info_.width_px, 3 * info_.height_px};
}

bool CameraProjector::projectPolygon(std::span<const Eigen::Vector3d> field_points,
                                     std::vector<cv::Point>& pixels) const {
  pixels.clear();
  clip_a_.clear();
  for (const auto& p : field_points) clip_a_.push_back(field_to_camera_ * p);
  // Sutherland-Hodgman against each plane in turn.
  for (const Plane& plane : planes_) {
    clip_b_.clear();
    const std::size_t n = clip_a_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d& a = clip_a_[i];
      const Eigen::Vector3d& b = clip_a_[(i + 1) % n];
      const double da = plane.normal.dot(a) + plane.offset;
      const double db = plane.normal.dot(b) + plane.offset;
      if (da >= 0) clip_b_.push_back(a);
      if ((da >= 0) != (db >= 0)) clip_b_.push_back(a + (b - a) * (da / (da - db)));
    }
    clip_a_.swap(clip_b_);
    if (clip_a_.size() < 3) return false;
  }
  for (const auto& c : clip_a_) pixels.push_back(toFixed(pixel(c)));
  return true;
}

bool CameraProjector::projectSegment(const Eigen::Vector3d& a_field, const Eigen::Vector3d& b_field,
                                     cv::Point& a_px, cv::Point& b_px) const {
  Eigen::Vector3d a = field_to_camera_ * a_field;
  Eigen::Vector3d b = field_to_camera_ * b_field;
  for (const Plane& plane : planes_) {
    const double da = plane.normal.dot(a) + plane.offset;
    const double db = plane.normal.dot(b) + plane.offset;
    if (da < 0 && db < 0) return false;
    if (da < 0) {
      a = a + (b - a) * (da / (da - db));
    } else if (db < 0) {
      b = a + (b - a) * (da / (da - db));
    }
  }
  a_px = toFixed(pixel(a));
  b_px = toFixed(pixel(b));
  return true;
}

}  // namespace cuefusion::sim2d
