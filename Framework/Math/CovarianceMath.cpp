#include "Framework/Math/CovarianceMath.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace cuefusion {

double majorAxisSigma(const Eigen::Matrix2d& covariance) {
  const Eigen::Matrix2d symmetric = 0.5 * (covariance + covariance.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(symmetric, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, solver.eigenvalues().maxCoeff()));
}

}  // namespace cuefusion
