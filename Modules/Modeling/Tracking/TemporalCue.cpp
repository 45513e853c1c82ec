#include "Modules/Modeling/Tracking/TemporalCue.h"

#include <Eigen/Geometry>
#include <cmath>

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion {
namespace {

/// Both bearings and the obstacle motion in the motion frame at the current position.
struct MotionFrame {
  double baseline_m = 0.0;
  double theta_previous = 0.0;
  double theta_now = 0.0;
  Eigen::Vector2d motion = Eigen::Vector2d::Zero();
  double heading = 0.0;  ///< direction of motion in the current robot frame
};

MotionFrame motionFrame(const BearingObservation& previous, const BearingObservation& current,
                        const Eigen::Vector2d& obstacle_motion_m) {
  // Where the current robot frame is in the previous one, and hence A in the current frame.
  const Pose2D delta = relative(previous.odometry, current.odometry);
  const Eigen::Vector2d a = inverseTransformPoint(delta, Eigen::Vector2d::Zero());
  MotionFrame f;
  f.baseline_m = a.norm();
  f.heading = std::atan2(-a.y(), -a.x());
  const double previous_direction = previous.bearing_rad - delta.rotation_rad;
  f.theta_previous = normalizeAngle(previous_direction - f.heading);
  f.theta_now = normalizeAngle(current.bearing_rad - f.heading);
  f.motion = Eigen::Rotation2Dd(-f.heading) * obstacle_motion_m;
  return f;
}

}  // namespace

double equation4H2(double theta_previous_rad, double theta_now_rad, double baseline_m,
                   double toward_motion_m, double lateral_motion_m) {
  const double t1 = std::tan(theta_previous_rad);
  const double t2 = std::tan(theta_now_rad);
  return t2 * (t1 * baseline_m + t1 * toward_motion_m + lateral_motion_m) / (t2 - t1);
}

Triangulation triangulate(const BearingObservation& previous, const BearingObservation& current,
                          const Eigen::Vector2d& obstacle_motion_m,
                          const TriangulationLimits& limits) {
  const MotionFrame f = motionFrame(previous, current, obstacle_motion_m);
  Triangulation t;
  t.baseline_m = f.baseline_m;
  t.parallax_rad = normalizeAngle(f.theta_now - f.theta_previous);
  if (f.baseline_m < limits.min_baseline_m) {
    t.status = TriangulationStatus::short_baseline;
    return t;
  }
  if (std::abs(t.parallax_rad) < limits.min_parallax_rad) {
    t.status = TriangulationStatus::small_parallax;
    return t;
  }
  // Paper variables: x = motion towards the robot along the travel direction, y = lateral.
  const double x = -f.motion.x();
  const double y = f.motion.y();
  const double s1 = std::sin(f.theta_previous);
  const double c1 = std::cos(f.theta_previous);
  const double s2 = std::sin(f.theta_now);
  const double c2 = std::cos(f.theta_now);
  const double denominator = std::sin(t.parallax_rad);
  const double range_now = (f.baseline_m * s1 + x * s1 + y * c1) / denominator;
  const double range_previous = (f.baseline_m * s2 + x * s2 + y * c2) / denominator;
  if (!(range_now > 0.0) || !(range_previous > 0.0)) {
    t.status = TriangulationStatus::behind;
    return t;
  }
  if (range_now > limits.max_distance_m) {
    t.status = TriangulationStatus::out_of_range;
    return t;
  }
  t.status = TriangulationStatus::ok;
  t.distance_m = range_now;
  t.h2_m = range_now * s2;
  const Eigen::Vector2d in_motion_frame(range_now * c2, range_now * s2);
  t.position_m = Eigen::Rotation2Dd(f.heading) * in_motion_frame;
  return t;
}

double triangulationDistanceStd(const BearingObservation& previous,
                                const BearingObservation& current,
                                const Eigen::Vector2d& obstacle_motion_m, double bearing_std_rad,
                                double motion_std_m, double baseline_std_m,
                                double rotation_std_rad) {
  const MotionFrame f = motionFrame(previous, current, obstacle_motion_m);
  const double x = -f.motion.x();
  const double y = f.motion.y();
  auto range = [&](double th1, double th2, double b, double xx, double yy) {
    return (b * std::sin(th1) + xx * std::sin(th1) + yy * std::cos(th1)) / std::sin(th2 - th1);
  };
  const double r = range(f.theta_previous, f.theta_now, f.baseline_m, x, y);
  const double eps = 1e-6;
  const double d_th1 = (range(f.theta_previous + eps, f.theta_now, f.baseline_m, x, y) - r) / eps;
  const double d_th2 = (range(f.theta_previous, f.theta_now + eps, f.baseline_m, x, y) - r) / eps;
  const double denominator = std::sin(f.theta_now - f.theta_previous);
  const double d_b = std::sin(f.theta_previous) / denominator;
  const double d_x = d_b;
  const double d_y = std::cos(f.theta_previous) / denominator;
  const double var =
      d_th1 * d_th1 * (bearing_std_rad * bearing_std_rad + rotation_std_rad * rotation_std_rad) +
      d_th2 * d_th2 * bearing_std_rad * bearing_std_rad +
      (d_x * d_x + d_y * d_y) * motion_std_m * motion_std_m +
      d_b * d_b * baseline_std_m * baseline_std_m;
  return std::sqrt(var);
}

}  // namespace cuefusion
