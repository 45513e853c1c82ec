#include "Modules/Modeling/Tracking/SchemeMeasurement.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace cuefusion {

Eigen::Vector2d FusedMeasurement::position() const {
  return {distance_m * std::cos(bearing_rad), distance_m * std::sin(bearing_rad)};
}

Eigen::Matrix2d polarCovariance(double bearing_rad, double radial_std_m, double tangential_std_m) {
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(bearing_rad).toRotationMatrix();
  const Eigen::Vector2d axes(radial_std_m * radial_std_m, tangential_std_m * tangential_std_m);
  return rotation * axes.asDiagonal() * rotation.transpose();
}

PolarStd polarStd(const Eigen::Vector2d& position_m, const Eigen::Matrix2d& covariance) {
  const double distance = std::max(position_m.norm(), 0.05);
  const Eigen::Vector2d radial = position_m / distance;
  const Eigen::Vector2d across(-radial.y(), radial.x());
  return {std::sqrt(std::max(0.0, radial.dot(covariance * radial))),
          std::sqrt(std::max(0.0, across.dot(covariance * across))) / distance};
}

}  // namespace cuefusion
