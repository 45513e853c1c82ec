#pragma once
// Operations on Pose2D (plain data in Representations/).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "Representations/Pose2D.h"

namespace cuefusion {

/// Angle wrapped into (-pi, pi].
inline double normalizeAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

/// `from_rad` turned towards `to_rad` the short way round, by at most `max_step_rad` (>= 0).
inline double turnTowards(double from_rad, double to_rad, double max_step_rad) {
  const double turn = normalizeAngle(to_rad - from_rad);
  return normalizeAngle(from_rad + std::clamp(turn, -max_step_rad, max_step_rad));
}

/// a * b: b expressed in a's frame, composed into the parent frame.
inline Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const Eigen::Rotation2Dd r(a.rotation_rad);
  return {a.translation_m + r * b.translation_m, normalizeAngle(a.rotation_rad + b.rotation_rad)};
}

/// The inverse pose.
inline Pose2D inverse(const Pose2D& a) {
  const Eigen::Rotation2Dd r(-a.rotation_rad);
  return {-(r * a.translation_m), normalizeAngle(-a.rotation_rad)};
}

/// b relative to a (a^-1 * b): e.g. the odometry delta between two accumulated poses.
inline Pose2D relative(const Pose2D& a, const Pose2D& b) { return compose(inverse(a), b); }

/// A point in a's frame mapped into the parent frame.
inline Eigen::Vector2d transformPoint(const Pose2D& a, const Eigen::Vector2d& p) {
  return a.translation_m + Eigen::Rotation2Dd(a.rotation_rad) * p;
}

/// A parent-frame point expressed in a's frame.
inline Eigen::Vector2d inverseTransformPoint(const Pose2D& a, const Eigen::Vector2d& p) {
  return Eigen::Rotation2Dd(-a.rotation_rad) * (p - a.translation_m);
}

}  // namespace cuefusion
