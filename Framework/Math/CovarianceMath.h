#pragma once
// Operations on 2-D covariance matrices shared by the tracker and the walker.

#include <Eigen/Core>

namespace cuefusion {

/// Standard deviation along the covariance's major axis (its symmetric part; >= 0).
double majorAxisSigma(const Eigen::Matrix2d& covariance);

}  // namespace cuefusion
