#pragma once
// The field's fixed structure as the robot knows it (a Location's configuration, not the
// simulator's truth): the barrier around the carpet, the goal posts and the nets.

#include <Eigen/Core>

namespace cuefusion {

/// Fixed structure of an SPL field in the field frame (origin at the centre); 0 switches a
/// part off (no barrier, no goals).
struct KnownFieldStructure {
  double barrier_half_x_m = 5.2;  ///< inner faces of the barrier: SPL carpet 10.4 x 7.4 m
  double barrier_half_y_m = 3.7;
  double goal_line_half_x_m = 4.5;  ///< the goal lines at x = +-4.5 m
  double goal_half_width_m = 0.75;  ///< post centres at y = +-0.75 m
  double goal_depth_m = 0.5;        ///< the net's back, behind the goal line
  double goal_post_radius_m = 0.05;

  template <class V>
  void visit(V& v) {
    v("barrier_half_x_m", barrier_half_x_m);
    v("barrier_half_y_m", barrier_half_y_m);
    v("goal_line_half_x_m", goal_line_half_x_m);
    v("goal_half_width_m", goal_half_width_m);
    v("goal_depth_m", goal_depth_m);
    v("goal_post_radius_m", goal_post_radius_m);
  }
};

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
