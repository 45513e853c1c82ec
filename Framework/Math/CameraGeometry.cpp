#include "Framework/Math/CameraGeometry.h"

#include <cmath>

namespace cuefusion {
namespace {

/// A pixel's ray projected on the ground: the camera's ground position and the unit direction.
class GroundRay {
 public:
  GroundRay(const Eigen::Isometry3d& camera_to_robot, const CameraInfo& info,
            const Eigen::Vector2d& pixel)
      : camera_(camera_to_robot.translation().head<2>()),
        ray_(pixelRay(camera_to_robot, info, pixel).head<2>()) {}

  /// The point on the ray distance_m from the robot origin, in front of the camera.
  [[nodiscard]] std::optional<Eigen::Vector2d> pointAtDistance(double distance_m) const {
    if (!(ray_.norm() > 1e-9) || !(distance_m > 0.0)) return std::nullopt;
    const Eigen::Vector2d direction = ray_.normalized();
    // |camera + s direction| = distance: the far root (in front of the camera).
    const double along = camera_.dot(direction);
    const double discriminant = along * along - camera_.squaredNorm() + distance_m * distance_m;
    if (discriminant < 0.0) return std::nullopt;
    const double s = -along + std::sqrt(discriminant);
    if (!(s > 0.0)) return std::nullopt;
    return Eigen::Vector2d(camera_ + s * direction);
  }

 private:
  Eigen::Vector2d camera_;
  Eigen::Vector2d ray_;
};

}  // namespace

CameraInfo makeCameraInfo(int width_px, int height_px, double diagonal_fov_rad) {
  CameraInfo info;
  info.width_px = width_px;
  info.height_px = height_px;
  const double diagonal_px = std::hypot(width_px, height_px);
  const double f = 0.5 * diagonal_px / std::tan(0.5 * diagonal_fov_rad);
  info.fx_px = f;
  info.fy_px = f;
  info.cx_px = 0.5 * (width_px - 1);
  info.cy_px = 0.5 * (height_px - 1);
  info.horizontal_fov_rad = 2.0 * std::atan(0.5 * width_px / f);
  info.vertical_fov_rad = 2.0 * std::atan(0.5 * height_px / f);
  return info;
}

Eigen::Isometry3d cameraToRobot(const HeadKinematics& k, double head_yaw_rad,
                                double head_pitch_rad) {
  Eigen::Matrix3d optical_to_body;
  optical_to_body << 0, 0, 1,  //
      -1, 0, 0,                //
      0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(0, 0, k.neck_height_m));
  t.rotate(Eigen::AngleAxisd(head_yaw_rad, Eigen::Vector3d::UnitZ()));
  t.rotate(Eigen::AngleAxisd(head_pitch_rad, Eigen::Vector3d::UnitY()));
  t.translate(Eigen::Vector3d(k.camera_forward_m, 0, k.camera_up_m));
  t.rotate(Eigen::AngleAxisd(k.camera_tilt_rad, Eigen::Vector3d::UnitY()));
  t.rotate(optical_to_body);
  return t;
}

std::optional<Eigen::Vector2d> projectToImage(const Eigen::Isometry3d& camera_to_robot,
                                              const CameraInfo& info,
                                              const Eigen::Vector3d& point_robot,
                                              double min_depth_m) {
  const Eigen::Vector3d p = camera_to_robot.inverse() * point_robot;
  if (p.z() <= min_depth_m) return std::nullopt;
  return Eigen::Vector2d(info.fx_px * p.x() / p.z() + info.cx_px,
                         info.fy_px * p.y() / p.z() + info.cy_px);
}

Eigen::Vector3d pixelRay(const Eigen::Isometry3d& camera_to_robot, const CameraInfo& info,
                         const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d optical((pixel.x() - info.cx_px) / info.fx_px,
                                (pixel.y() - info.cy_px) / info.fy_px, 1.0);
  return (camera_to_robot.linear() * optical).normalized();
}

std::optional<Eigen::Vector3d> imageToPlane(const Eigen::Isometry3d& camera_to_robot,
                                            const CameraInfo& info, const Eigen::Vector2d& pixel,
                                            double height_m) {
  const Eigen::Vector3d origin = camera_to_robot.translation();
  const Eigen::Vector3d ray = pixelRay(camera_to_robot, info, pixel);
  if (std::abs(ray.z()) < 1e-9) return std::nullopt;
  const double s = (height_m - origin.z()) / ray.z();
  if (s <= 0) return std::nullopt;
  return origin + s * ray;
}

std::optional<Eigen::Vector2d> groundPointAtDistance(const Eigen::Isometry3d& camera_to_robot,
                                                     const CameraInfo& info,
                                                     const Eigen::Vector2d& pixel,
                                                     double distance_m) {
  return GroundRay(camera_to_robot, info, pixel).pointAtDistance(distance_m);
}

double bearingAtDistance(const Eigen::Isometry3d& camera_to_robot, const CameraInfo& info,
                         const Eigen::Vector2d& pixel, double distance_m) {
  const auto point = groundPointAtDistance(camera_to_robot, info, pixel, distance_m);
  if (!point) return bearingOfPixel(camera_to_robot, info, pixel);
  return std::atan2(point->y(), point->x());
}

double bearingOfPixel(const Eigen::Isometry3d& camera_to_robot, const CameraInfo& info,
                      const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d ray = pixelRay(camera_to_robot, info, pixel);
  const Eigen::Vector3d origin = camera_to_robot.translation();
  // The bearing seen from the robot origin of the ray's far point projected on the ground;
  // far along the ray the camera's small offset from the origin no longer matters.
  const Eigen::Vector3d far = origin + 20.0 * ray;
  return std::atan2(far.y(), far.x());
}

std::optional<double> distanceFromHeight(const Eigen::Isometry3d& camera_to_robot,
                                         const CameraInfo& info, double u_px, double v_top_px,
                                         double v_bottom_px, double object_height_m) {
  const double measured = v_bottom_px - v_top_px;
  if (!(measured > 0.5) || !(object_height_m > 0)) return std::nullopt;
  const Eigen::Vector2d centre(u_px, 0.5 * (v_top_px + v_bottom_px));
  const double bearing = bearingOfPixel(camera_to_robot, info, centre);
  const Eigen::Vector2d direction(std::cos(bearing), std::sin(bearing));
  const GroundRay column(camera_to_robot, info, centre);
  auto spanAt = [&](double d) -> std::optional<double> {
    // On the column's ray, d from the robot origin (the camera sits ahead of the origin).
    const Eigen::Vector2d g = column.pointAtDistance(d).value_or(Eigen::Vector2d(d * direction));
    auto top = projectToImage(camera_to_robot, info, {g.x(), g.y(), object_height_m});
    auto bottom = projectToImage(camera_to_robot, info, {g.x(), g.y(), 0.0});
    if (!top || !bottom) return std::nullopt;
    return bottom->y() - top->y();
  };
  // The span shrinks monotonically with distance in front of the camera: bisect.
  double near = 0.05;
  double far = 30.0;
  auto spanNear = spanAt(near);
  while (!spanNear && near < far) {
    near *= 1.5;
    spanNear = spanAt(near);
  }
  if (!spanNear || *spanNear < measured) return near;  // nearer than we can resolve
  const auto spanFar = spanAt(far);
  if (spanFar && *spanFar > measured) return far;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (near + far);
    const auto span = spanAt(mid);
    if (span && *span > measured) {
      near = mid;
    } else {
      far = mid;
    }
  }
  return 0.5 * (near + far);
}

}  // namespace cuefusion
