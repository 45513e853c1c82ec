#include "Sim2D/Camera/FieldGeometry.h"

#include <cmath>
#include <numbers>

namespace cuefusion::sim2d {

namespace {

const cv::Vec3f kGoalWhite(236, 238, 238);
const cv::Vec3f kNetGrey(200, 200, 196);
const cv::Vec3f kBarrier(118, 104, 92);

/// A straight line of the given width between two ground points.
GroundPolygon strip(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width_m) {
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d n(-d.y() * 0.5 * width_m, d.x() * 0.5 * width_m);
  const Eigen::Vector2d a0 = a - d * 0.5 * width_m;  // extend by half a width: clean corners
  const Eigen::Vector2d b0 = b + d * 0.5 * width_m;
  return {{a0.x() - n.x(), a0.y() - n.y(), 0.0},
          {b0.x() - n.x(), b0.y() - n.y(), 0.0},
          {b0.x() + n.x(), b0.y() + n.y(), 0.0},
          {a0.x() + n.x(), a0.y() + n.y(), 0.0}};
}

}  // namespace

Eigen::Vector2d carpetHalfExtents(const FieldDimensions& f) {
  return {0.5 * f.length_m + f.border_m, 0.5 * f.width_m + f.border_m};
}

std::vector<GroundPolygon> fieldLinePolygons(const FieldDimensions& f) {
  std::vector<GroundPolygon> lines;
  const double w = f.line_width_m;
  const double hx = 0.5 * f.length_m;
  const double hy = 0.5 * f.width_m;
  auto line = [&](double x0, double y0, double x1, double y1) {
    lines.push_back(strip({x0, y0}, {x1, y1}, w));
  };
  line(-hx, -hy, hx, -hy);
  line(-hx, hy, hx, hy);
  line(-hx, -hy, -hx, hy);
  line(hx, -hy, hx, hy);
  line(0, -hy, 0, hy);
  line(-0.05, 0, 0.05, 0);  // centre mark (crosses the centre line)
  for (const double side : {-1.0, 1.0}) {
    const double goal_x = side * hx;
    const double pa_x = side * (hx - f.penalty_area_length_m);
    const double pa_y = 0.5 * f.penalty_area_width_m;
    line(pa_x, -pa_y, pa_x, pa_y);
    line(goal_x, -pa_y, pa_x, -pa_y);
    line(goal_x, pa_y, pa_x, pa_y);
    const double ga_x = side * (hx - f.goal_area_length_m);
    const double ga_y = 0.5 * f.goal_area_width_m;
    line(ga_x, -ga_y, ga_x, ga_y);
    line(goal_x, -ga_y, ga_x, -ga_y);
    line(goal_x, ga_y, ga_x, ga_y);
    const double mark_x = side * (hx - f.penalty_mark_distance_m);
    line(mark_x - 0.05, 0, mark_x + 0.05, 0);
    line(mark_x, -0.05, mark_x, 0.05);
  }
  // Centre circle as ring segments, each a convex quad.
  const double r = 0.5 * f.center_circle_diameter_m;
  constexpr int kSegments = 64;
  const double ri = r - 0.5 * w;
  // The outer radius is raised so that the chords of the segments stay outside r + w/2.
  const double ro = (r + 0.5 * w) / std::cos(std::numbers::pi / kSegments);
  for (int i = 0; i < kSegments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / kSegments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / kSegments;
    lines.push_back({{ri * std::cos(a0), ri * std::sin(a0), 0.0},
                     {ro * std::cos(a0), ro * std::sin(a0), 0.0},
                     {ro * std::cos(a1), ro * std::sin(a1), 0.0},
                     {ri * std::cos(a1), ri * std::sin(a1), 0.0}});
  }
  return lines;
}

GoalGeometry goalGeometry(const FieldDimensions& f, int side) {
  GoalGeometry goal;
  const double s = side >= 0 ? 1.0 : -1.0;
  const double r = 0.5 * f.goal_post_diameter_m;
  const double x = s * (0.5 * f.length_m + r);  // posts stand just behind the goal line
  const double hy = 0.5 * f.goal_width_m;
  const double h = f.goal_height_m;
  const double back = s * (0.5 * f.length_m + f.goal_depth_m);
  for (const double y : {-hy, hy}) {
    goal.frame.push_back(
        makePrism({x, y}, {r, r}, 0.0, h, 0.0, 8, kGoalWhite, ColorClass::goal_white));
  }
  goal.frame.push_back(
      makeBox({x, 0.0, h - r}, {r * 0.9, hy, r}, 0.0, kGoalWhite, ColorClass::goal_white));
  // Back frame: a thinner bar along the top of the net and two back posts.
  const double rb = 0.4 * r;
  goal.frame.push_back(
      makeBox({back, 0.0, h - rb}, {rb, hy, rb}, 0.0, kNetGrey, ColorClass::goal_white));
  for (const double y : {-hy, hy}) {
    goal.frame.push_back(
        makeBox({back, y, 0.5 * h}, {rb, rb, 0.5 * h}, 0.0, kNetGrey, ColorClass::goal_white));
  }
  // Net: a 10 cm mesh on the back and both sides, and on the roof.
  constexpr double kMesh = 0.1;
  const int ny = static_cast<int>(std::round(2 * hy / kMesh));
  const int nz = static_cast<int>(std::round(h / kMesh));
  const int nx = std::max(1, static_cast<int>(std::round(f.goal_depth_m / kMesh)));
  for (int i = 0; i <= ny; ++i) {
    const double y = -hy + 2 * hy * i / ny;
    goal.net.push_back({Eigen::Vector3d(back, y, 0.0), Eigen::Vector3d(back, y, h)});
    goal.net.push_back({Eigen::Vector3d(x, y, h), Eigen::Vector3d(back, y, h)});
  }
  for (int k = 0; k <= nz; ++k) {
    const double z = h * k / nz;
    goal.net.push_back({Eigen::Vector3d(back, -hy, z), Eigen::Vector3d(back, hy, z)});
    for (const double y : {-hy, hy}) {
      goal.net.push_back({Eigen::Vector3d(x, y, z), Eigen::Vector3d(back, y, z)});
    }
  }
  for (int j = 0; j <= nx; ++j) {
    const double xx = x + (back - x) * j / nx;
    goal.net.push_back({Eigen::Vector3d(xx, -hy, h), Eigen::Vector3d(xx, hy, h)});
    for (const double y : {-hy, hy}) {
      goal.net.push_back({Eigen::Vector3d(xx, y, 0.0), Eigen::Vector3d(xx, y, h)});
    }
  }
  goal.center = Eigen::Vector3d(0.5 * (x + back), 0.0, 0.5 * h);
  return goal;
}

std::vector<Face> barrierFaces(const FieldDimensions& f) {
  std::vector<Face> faces;
  if (!(f.barrier_height_m > 0)) return faces;
  const Eigen::Vector2d c = carpetHalfExtents(f);
  const double h = f.barrier_height_m;
  const std::array<Eigen::Vector2d, 4> corners = {
      Eigen::Vector2d(c.x(), -c.y()), Eigen::Vector2d(c.x(), c.y()), Eigen::Vector2d(-c.x(), c.y()),
      Eigen::Vector2d(-c.x(), -c.y())};
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = corners[i];
    const Eigen::Vector2d& b = corners[(i + 1) % 4];
    const Eigen::Vector2d edge = b - a;
    Face face;
    face.points = {{a.x(), a.y(), 0.0}, {b.x(), b.y(), 0.0}, {b.x(), b.y(), h}, {a.x(), a.y(), h}};
    face.normal = -Eigen::Vector3d(edge.y(), -edge.x(), 0.0).normalized();  // facing inwards
    face.color_bgr = kBarrier;
    face.color_class = ColorClass::background;
    faces.push_back(std::move(face));
  }
  return faces;
}

}  // namespace cuefusion::sim2d
