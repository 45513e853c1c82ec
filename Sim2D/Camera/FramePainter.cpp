#include "Sim2D/Camera/FramePainter.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace cuefusion::sim2d {

namespace {

cv::Scalar scalar(const cv::Vec3f& c, double shade) {
  return {std::min(255.0, c[0] * shade), std::min(255.0, c[1] * shade),
          std::min(255.0, c[2] * shade)};
}

}  // namespace

double faceShade(const Eigen::Vector3d& normal) {
  // Mostly from above, a little from one side, so that a figure's faces differ with heading.
  const Eigen::Vector3d light = Eigen::Vector3d(0.35, 0.25, 1.0).normalized();
  constexpr double kAmbient = 0.72;
  return kAmbient + (1.0 - kAmbient) * std::max(0.0, normal.dot(light));
}

FramePainter::FramePainter(const CameraProjector& camera, cv::Mat& bgr, cv::Mat* class_mask,
                           cv::Mat& slots, int obstacle_count)
    : camera_(camera),
      bgr_(bgr),
      class_mask_(class_mask),
      slots_(slots),
      camera_position_(camera.cameraPosition()),
      obstacle_polygons_(static_cast<std::size_t>(std::max(0, obstacle_count))) {}

void FramePainter::fill(const std::vector<cv::Point>& pixels, const cv::Vec3f& color_bgr,
                        ColorClass color_class, int slot) {
  constexpr int shift = CameraProjector::kShift;
  cv::fillConvexPoly(bgr_, pixels, scalar(color_bgr, 1.0), cv::LINE_8, shift);
  if (class_mask_) {
    cv::fillConvexPoly(*class_mask_, pixels, cv::Scalar(static_cast<int>(color_class)), cv::LINE_8,
                       shift);
  }
  cv::fillConvexPoly(slots_, pixels, cv::Scalar(slot), cv::LINE_8, shift);
  if (slot >= 0) obstacle_polygons_[static_cast<std::size_t>(slot)].push_back(pixels);
}

void FramePainter::polygon(const std::vector<Eigen::Vector3d>& field_points,
                           const cv::Vec3f& color_bgr, ColorClass color_class) {
  if (camera_.projectPolygon(field_points, scratch_)) fill(scratch_, color_bgr, color_class, -1);
}

void FramePainter::solid(const Solid& solid, int slot) {
  for (const Face& face : solid.faces) {
    if (face.normal.dot(face.points.front() - camera_position_) >= 0) continue;  // back face
    if (!camera_.projectPolygon(face.points, scratch_)) continue;
    const double shade = faceShade(face.normal);
    fill(scratch_, face.color_bgr * static_cast<float>(shade), face.color_class, slot);
    for (const Decal& decal : face.decals) {
      if (camera_.projectPolygon(decal.points, scratch_)) {
        // Decals lie inside their face: their pixels are already the slot's.
        fill(scratch_, decal.color_bgr * static_cast<float>(shade), decal.color_class, slot);
        if (slot >= 0) obstacle_polygons_[static_cast<std::size_t>(slot)].pop_back();
      }
    }
  }
}

void FramePainter::segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const cv::Vec3f& color_bgr, ColorClass color_class) {
  cv::Point pa, pb;
  if (!camera_.projectSegment(a, b, pa, pb)) return;
  constexpr int shift = CameraProjector::kShift;
  cv::line(bgr_, pa, pb, scalar(color_bgr, 1.0), 1, cv::LINE_8, shift);
  if (class_mask_) {
    cv::line(*class_mask_, pa, pb, cv::Scalar(static_cast<int>(color_class)), 1, cv::LINE_8, shift);
  }
  cv::line(slots_, pa, pb, cv::Scalar(-1), 1, cv::LINE_8, shift);
}

void FramePainter::sphere(const Eigen::Vector3d& center, double radius_m,
                          const cv::Vec3f& color_bgr, ColorClass color_class) {
  const Eigen::Vector3d c = camera_.toCamera(center);
  if (c.z() <= radius_m + CameraProjector::kNearPlane_m) return;
  const Eigen::Vector2d p = camera_.pixel(c);
  // Silhouette radius of a sphere: f * r / sqrt(z^2 - r^2) along the axis; close enough off it.
  const double r_px =
      camera_.info().fx_px * radius_m / std::sqrt(c.z() * c.z() - radius_m * radius_m);
  const cv::Rect band = camera_.guardBand();
  if (p.x() + r_px < band.x || p.y() + r_px < band.y || p.x() - r_px > band.br().x ||
      p.y() - r_px > band.br().y || r_px > 4 * band.width) {
    return;
  }
  constexpr int shift = CameraProjector::kShift;
  constexpr double scale = 1 << shift;
  const cv::Point centre(static_cast<int>(p.x() * scale), static_cast<int>(p.y() * scale));
  const int radius = std::max(1, static_cast<int>(r_px * scale));
  cv::circle(bgr_, centre, radius, scalar(color_bgr, 0.8), cv::FILLED, cv::LINE_8, shift);
  // Lit from above: a brighter cap.
  const cv::Point cap(centre.x, centre.y - radius / 4);
  cv::circle(bgr_, cap, std::max(1, radius * 2 / 3), scalar(color_bgr, 1.0), cv::FILLED, cv::LINE_8,
             shift);
  if (class_mask_) {
    cv::circle(*class_mask_, centre, radius, cv::Scalar(static_cast<int>(color_class)), cv::FILLED,
               cv::LINE_8, shift);
  }
  cv::circle(slots_, centre, radius, cv::Scalar(-1), cv::FILLED, cv::LINE_8, shift);
}

}  // namespace cuefusion::sim2d
