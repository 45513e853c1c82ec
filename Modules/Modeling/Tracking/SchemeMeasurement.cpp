#include "Modules/Modeling/Tracking/SchemeMeasurement.h"

#include <Eigen/Geometry>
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

}  // namespace cuefusion
