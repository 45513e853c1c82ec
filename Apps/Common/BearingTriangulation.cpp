#include "Apps/Common/BearingTriangulation.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace cuefusion::app {

std::optional<Eigen::Vector2d> intersectBearings(const std::vector<BearingRay>& rays,
                                                 double min_spread) {
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d right = Eigen::Vector2d::Zero();
  for (const auto& ray : rays) {
    if (!ray.origin_m.allFinite() || !std::isfinite(ray.angle_rad)) continue;
    const Eigen::Vector2d d(std::cos(ray.angle_rad), std::sin(ray.angle_rad));
    // Projection onto the ray's normal: the perpendicular offset of a point from the ray.
    const Eigen::Matrix2d across = Eigen::Matrix2d::Identity() - d * d.transpose();
    normal += across;
    right += across * ray.origin_m;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(normal, Eigen::EigenvaluesOnly);
  if (!(eigen.eigenvalues().minCoeff() >= min_spread)) return std::nullopt;
  const Eigen::Vector2d point = normal.inverse() * right;
  if (!point.allFinite()) return std::nullopt;
  return point;
}

}  // namespace cuefusion::app
