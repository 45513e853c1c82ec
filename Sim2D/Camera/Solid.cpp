#include "Sim2D/Camera/Solid.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace cuefusion::sim2d {

namespace {

/// A vertical prism over a convex counter-clockwise footprint.
Solid extrude(const std::vector<Eigen::Vector2d>& footprint, double z0, double z1,
              const cv::Vec3f& color_bgr, ColorClass color_class) {
  Solid solid;
  const std::size_t n = footprint.size();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : footprint) mean += p;
  mean /= static_cast<double>(n);
  solid.center = Eigen::Vector3d(mean.x(), mean.y(), 0.5 * (z0 + z1));
  solid.faces.reserve(n + 2);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = footprint[i];
    const Eigen::Vector2d& b = footprint[(i + 1) % n];
    const Eigen::Vector2d edge = b - a;
    Face face;
    face.points = {{a.x(), a.y(), z0}, {b.x(), b.y(), z0}, {b.x(), b.y(), z1}, {a.x(), a.y(), z1}};
    face.normal = Eigen::Vector3d(edge.y(), -edge.x(), 0.0).normalized();
    face.color_bgr = color_bgr;
    face.color_class = color_class;
    solid.faces.push_back(std::move(face));
  }
  Face top;
  Face bottom;
  for (std::size_t i = 0; i < n; ++i) {
    top.points.emplace_back(footprint[i].x(), footprint[i].y(), z1);
    bottom.points.emplace_back(footprint[n - 1 - i].x(), footprint[n - 1 - i].y(), z0);
  }
  top.normal = Eigen::Vector3d::UnitZ();
  bottom.normal = -Eigen::Vector3d::UnitZ();
  top.color_bgr = bottom.color_bgr = color_bgr;
  top.color_class = bottom.color_class = color_class;
  solid.faces.push_back(std::move(top));
  solid.faces.push_back(std::move(bottom));
  return solid;
}

}  // namespace

Solid makeBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents, double yaw_rad,
              const cv::Vec3f& color_bgr, ColorClass color_class) {
  const Eigen::Vector2d c = center.head<2>();
  const Eigen::Vector2d ex(std::cos(yaw_rad) * half_extents.x(),
                           std::sin(yaw_rad) * half_extents.x());
  const Eigen::Vector2d ey(-std::sin(yaw_rad) * half_extents.y(),
                           std::cos(yaw_rad) * half_extents.y());
  // Counter-clockwise from above, starting at the front-right corner: the first side face is
  // the front (+x) face, then left, back, right.
  const std::vector<Eigen::Vector2d> footprint = {c + ex - ey, c + ex + ey, c - ex + ey,
                                                  c - ex - ey};
  Solid box = extrude(footprint, center.z() - half_extents.z(), center.z() + half_extents.z(),
                      color_bgr, color_class);
  box.center = center;
  return box;
}

Solid makePrism(const Eigen::Vector2d& center_xy, const Eigen::Vector2d& radii, double z0,
                double z1, double yaw_rad, int sides, const cv::Vec3f& color_bgr,
                ColorClass color_class) {
  sides = std::max(sides, 3);
  std::vector<Eigen::Vector2d> footprint;
  footprint.reserve(static_cast<std::size_t>(sides));
  // Corners offset by half a step so that a face (not a corner) looks along +x.
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * std::numbers::pi * (i - 0.5) / sides;
    const Eigen::Vector2d local(radii.x() * std::cos(a), radii.y() * std::sin(a));
    footprint.push_back(center_xy + Eigen::Rotation2Dd(yaw_rad) * local);
  }
  return extrude(footprint, z0, z1, color_bgr, color_class);
}

bool addBandDecal(Face& face, double z0, double z1, double s0, double s1,
                  const cv::Vec3f& color_bgr, ColorClass color_class) {
  if (face.points.size() != 4 || std::abs(face.normal.z()) > 1e-9) return false;
  const double bottom = face.points[0].z();
  const double top = face.points[3].z();
  z0 = std::max(z0, bottom);
  z1 = std::min(z1, top);
  if (!(z1 > z0) || !(s1 > s0)) return false;
  const Eigen::Vector3d a = face.points[0];
  const Eigen::Vector3d b = face.points[1];
  const Eigen::Vector3d p = a + s0 * (b - a);
  const Eigen::Vector3d q = a + s1 * (b - a);
  Decal decal;
  decal.points = {{p.x(), p.y(), z0}, {q.x(), q.y(), z0}, {q.x(), q.y(), z1}, {p.x(), p.y(), z1}};
  decal.color_bgr = color_bgr;
  decal.color_class = color_class;
  face.decals.push_back(std::move(decal));
  return true;
}

}  // namespace cuefusion::sim2d
