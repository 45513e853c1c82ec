#pragma once
// Pinhole camera geometry shared by the simulator's renderer and the perception modules, so
// that what Sim2D draws and what CameraMatrixProvider assumes are the same model.
//
// Frames: robot frame x forward, y left, z up, origin on the ground between the feet.
// Camera (optical) frame as OpenCV: x right, y down, z along the optical axis.
// Pixel (u, v): u = fx * X / Z + cx, v = fy * Y / Z + cy; (0, 0) is the top-left pixel's centre.

#include <Eigen/Geometry>
#include <optional>

#include "Representations/Infrastructure/CameraInfo.h"

namespace cuefusion {

/// The NAO head kinematics that place the camera on the robot.
struct HeadKinematics {
  double neck_height_m = 0.4265;     ///< head yaw/pitch joint above the ground
  double camera_forward_m = 0.0539;  ///< top camera in front of the pitch joint
  double camera_up_m = 0.0679;       ///< top camera above the pitch joint
  double camera_tilt_rad = 0.0209;   ///< camera looks this much further down (1.2 deg)
};

/// CameraInfo for a width x height image with the given diagonal field of view.
CameraInfo makeCameraInfo(int width_px, int height_px, double diagonal_fov_rad);

/// Camera-to-robot transform for the head joints (yaw left-positive, pitch down-positive).
Eigen::Isometry3d cameraToRobot(const HeadKinematics& kinematics, double head_yaw_rad,
                                double head_pitch_rad);

/// Pixel of a robot-frame point, or nothing if it is behind the camera (Z <= min_depth).
std::optional<Eigen::Vector2d> projectToImage(const Eigen::Isometry3d& camera_to_robot,
                                              const CameraInfo& info,
                                              const Eigen::Vector3d& point_robot,
                                              double min_depth_m = 1e-3);

/// Unit ray direction (robot frame) through a pixel.
Eigen::Vector3d pixelRay(const Eigen::Isometry3d& camera_to_robot, const CameraInfo& info,
                         const Eigen::Vector2d& pixel);

/// Where a pixel's ray meets the plane z = height_m (robot frame), if it does (in front).
std::optional<Eigen::Vector3d> imageToPlane(const Eigen::Isometry3d& camera_to_robot,
                                            const CameraInfo& info, const Eigen::Vector2d& pixel,
                                            double height_m = 0.0);

/// The point on a pixel's ray, projected on the ground, that is distance_m from the robot
/// origin (robot frame); nothing if the ray never gets that far from the origin in front of
/// the camera.
std::optional<Eigen::Vector2d> groundPointAtDistance(const Eigen::Isometry3d& camera_to_robot,
                                                     const CameraInfo& info,
                                                     const Eigen::Vector2d& pixel,
                                                     double distance_m);

/// Bearing from the robot origin (left-positive) of an object seen at a pixel and known to be
/// distance_m away: exact despite the camera's offset from the origin (bearingOfPixel, the ray's
/// far point, is off by offset x sin(angle off the head's axis) / distance: about 0.7 degrees for
/// an object 2 m away at the image's edge). bearingOfPixel where there is no such point.
double bearingAtDistance(const Eigen::Isometry3d& camera_to_robot, const CameraInfo& info,
                         const Eigen::Vector2d& pixel, double distance_m);

/// Bearing (robot frame, left-positive) of the vertical plane through a pixel's ray, seen from
/// the robot origin at the ray's point 20 m out (use bearingAtDistance when the distance is
/// known).
double bearingOfPixel(const Eigen::Isometry3d& camera_to_robot, const CameraInfo& info,
                      const Eigen::Vector2d& pixel);

/// Ground distance (robot frame) of an upright object of known height whose image spans
/// rows v_top..v_bottom in column u: from the known physical size against its size in
/// pixels, through the camera pose (solved along the bearing ray, so head pitch is honoured).
/// Nothing when the span is degenerate.
std::optional<double> distanceFromHeight(const Eigen::Isometry3d& camera_to_robot,
                                         const CameraInfo& info, double u_px, double v_top_px,
                                         double v_bottom_px, double object_height_m);

}  // namespace cuefusion
