// Least-squares intersection of bearing rays: where a still obstacle is, from bearings alone
// taken at several known robot positions. The reference that experiment h2 holds Eq. 4 and the
// tracker against: with a still obstacle no cue of the bearings is left out of it.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace cuefusion::app {

/// A bearing ray in the field frame: from where it was taken, towards where.
struct BearingRay {
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  double angle_rad = 0.0;
};

/// The point nearest to every ray's line in the least-squares sense (perpendicular distances), or
/// nothing when the rays are too nearly parallel: the smallest eigenvalue of
/// sum(I - d d^T) must reach `min_spread` (two rays delta apart give 1 - cos(delta)).
std::optional<Eigen::Vector2d> intersectBearings(const std::vector<BearingRay>& rays,
                                                 double min_spread = 1e-4);

}  // namespace cuefusion::app
