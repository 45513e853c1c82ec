#include "Modules/Sensing/StructureEcho/StructureRays.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cuefusion {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Ray parameter of the segment a-b's hit (infinity: parallel or missed).
double raySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                  const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double denominator = cross(direction, ab);
  if (std::abs(denominator) < 1e-12) return kInfinity;
  const Eigen::Vector2d ao = a - origin;
  const double t = cross(ao, ab) / denominator;
  const double s = cross(ao, direction) / denominator;
  return t >= 0.0 && s >= 0.0 && s <= 1.0 ? t : kInfinity;
}

/// Ray parameter of the circle's first hit from outside (0 from inside; infinity: missed).
double rayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                 const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d oc = origin - centre;
  const double c = oc.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double b = oc.dot(direction);
  const double discriminant = b * b - c;
  if (b >= 0.0 || discriminant < 0.0) return kInfinity;
  return -b - std::sqrt(discriminant);
}

}  // namespace

double rayDistanceToStructure(const KnownFieldStructure& structure, const Eigen::Vector2d& origin,
                              const Eigen::Vector2d& direction, double max_range_m) {
  double nearest = kInfinity;
  // The barrier: the inner face of each of the four walls (the robot is inside the carpet).
  const double hx = structure.barrier_half_x_m;
  const double hy = structure.barrier_half_y_m;
  if (hx > 0.0 && hy > 0.0) {
    const Eigen::Vector2d corners[4] = {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
    for (int i = 0; i < 4; ++i)
      nearest = std::min(nearest, raySegment(origin, direction, corners[i], corners[(i + 1) % 4]));
  }
  const double gx = structure.goal_line_half_x_m;
  const double gy = structure.goal_half_width_m;
  if (gx > 0.0 && gy > 0.0) {
    for (double side : {1.0, -1.0}) {
      const double back = side * (gx + structure.goal_depth_m);
      // The net: the two sides (posts to the back corners) and the back.
      const Eigen::Vector2d net[4] = {{side * gx, gy}, {back, gy}, {back, -gy}, {side * gx, -gy}};
      if (structure.goal_depth_m > 0.0)
        for (int i = 0; i < 3; ++i)
          nearest = std::min(nearest, raySegment(origin, direction, net[i], net[i + 1]));
      for (double y : {gy, -gy})
        nearest = std::min(
            nearest, rayCircle(origin, direction, {side * gx, y}, structure.goal_post_radius_m));
    }
  }
  return nearest <= max_range_m ? nearest : kInfinity;
}

double coneDistanceToStructure(const KnownFieldStructure& structure, const Eigen::Vector2d& origin,
                               double axis_rad, double half_width_rad, int rays,
                               double max_range_m) {
  const int n = std::max(1, rays);
  double nearest = kInfinity;
  for (int i = 0; i < n; ++i) {
    const double angle =
        n == 1 ? axis_rad : axis_rad - half_width_rad + 2.0 * half_width_rad * i / (n - 1);
    nearest = std::min(
        nearest,
        rayDistanceToStructure(structure, origin, {std::cos(angle), std::sin(angle)}, max_range_m));
  }
  return nearest;
}

}  // namespace cuefusion
