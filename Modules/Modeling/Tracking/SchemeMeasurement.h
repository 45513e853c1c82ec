#pragma once
// One obstacle measurement of one processing scheme in one frame, with its expected errors
// from the learned error models, and the fused measurement of a group of them (Eq. 3).

#include <Eigen/Core>

#include "Modules/Modeling/ErrorModels/SchemeErrorModels.h"

namespace cuefusion {

/// A scheme's measurement of one obstacle, in robot polar coordinates.
struct SchemeMeasurement {
  Scheme scheme = Scheme::vm;
  double distance_m = 0.0;
  double bearing_rad = 0.0;       ///< the scheme's bearing (US: the cone axis)
  double distance_error_m = 0.1;  ///< expected absolute errors (learned models)
  double bearing_error_rad = 0.05;
  bool bearing_known = true;         ///< false for US: only the cone is known
  double cone_half_width_rad = 0.0;  ///< US: the bearing lies within bearing ± this
};

/// The Eq. 3 estimate of one group of measurements.
struct FusedMeasurement {
  double distance_m = 0.0;
  double bearing_rad = 0.0;
  double distance_error_m = 0.0;  ///< expected absolute error of the weighted mean
  double bearing_error_rad = 0.0;
  bool bearing_known = true;  ///< false when only US saw it (bearing = cone axis)
  double cone_half_width_rad = 0.0;
  unsigned schemes = 0;             ///< ObstacleScheme bits of the members
  double vision_bearing_rad = 0.0;  ///< weighted VC/VM bearing (valid when bearing_known)

  /// Robot-frame position of the estimate.
  [[nodiscard]] Eigen::Vector2d position() const;
};

/// Covariance of a polar measurement in Cartesian robot coordinates: radial std along the
/// bearing, tangential std across it (the Gaussian of the paper's Figure 3(a)).
Eigen::Matrix2d polarCovariance(double bearing_rad, double radial_std_m, double tangential_std_m);

/// The inverse view: a position estimate's std along its bearing (distance) and across it,
/// as an angle (bearing; the distance is floored at 5 cm).
struct PolarStd {
  double distance_std_m = 0.0;
  double bearing_std_rad = 0.0;
};
PolarStd polarStd(const Eigen::Vector2d& position_m, const Eigen::Matrix2d& covariance);

}  // namespace cuefusion
