#pragma once
// Ray and cone distances from a point on the field to its known structure (barrier, posts,
// nets): what a sonar cone would hear of the field itself.

#include <Eigen/Core>

#include "Representations/Modeling/KnownFieldStructure.h"

namespace cuefusion {

/// Distance along the ray from `origin` (field frame) in the unit direction `direction` to
/// the first known structure; infinity when it hits none within `max_range_m`.
[[nodiscard]] double rayDistanceToStructure(const KnownFieldStructure& structure,
                                            const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& direction, double max_range_m);

/// The nearest known structure inside a cone (apex `origin`, axis `axis_rad` in the field
/// frame, +-half_width_rad), sampled by `rays` rays across it; infinity when none is within
/// `max_range_m`.
[[nodiscard]] double coneDistanceToStructure(const KnownFieldStructure& structure,
                                             const Eigen::Vector2d& origin, double axis_rad,
                                             double half_width_rad, int rays, double max_range_m);

}  // namespace cuefusion
