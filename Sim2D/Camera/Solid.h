#pragma once
// Flat-shaded convex solids (boxes and vertical prisms) in the field frame, the building blocks
// of robots, goals and furniture. A convex solid's front faces never overlap each other in the
// image, so it is drawn without any ordering of its own faces.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "Representations/Perception/ColorClass.h"

namespace cuefusion::sim2d {

/// A coloured patch painted on a face (a team marker, a visor), drawn only with its face.
struct Decal {
  std::vector<Eigen::Vector3d> points;  ///< convex, in the face's plane, field frame
  cv::Vec3f color_bgr;
  ColorClass color_class = ColorClass::unknown;
};

/// One planar convex face with its outward normal.
struct Face {
  std::vector<Eigen::Vector3d> points;  ///< convex, field frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  cv::Vec3f color_bgr;
  ColorClass color_class = ColorClass::unknown;
  std::vector<Decal> decals;
};

/// A convex solid: its faces and a reference point for depth ordering.
struct Solid {
  std::vector<Face> faces;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
};

/// A box with the given centre and half extents, rotated by yaw about the vertical axis.
Solid makeBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents, double yaw_rad,
              const cv::Vec3f& color_bgr, ColorClass color_class);

/// A vertical prism over an ellipse-like polygon with `sides` corners (radii along its own x
/// and y), from z0 to z1, rotated by yaw. sides = 4 gives a diamond, 8 a rounded limb.
Solid makePrism(const Eigen::Vector2d& center_xy, const Eigen::Vector2d& radii, double z0,
                double z1, double yaw_rad, int sides, const cv::Vec3f& color_bgr,
                ColorClass color_class);

/// A decal on a vertical face: the part of the face between heights z0 and z1 and between the
/// fractions s0..s1 of its horizontal extent (0 = its first corner). Only for side faces made
/// by makeBox / makePrism (corners: bottom i, bottom i+1, top i+1, top i); false otherwise.
bool addBandDecal(Face& face, double z0, double z1, double s0, double s1,
                  const cv::Vec3f& color_bgr, ColorClass color_class);

}  // namespace cuefusion::sim2d
