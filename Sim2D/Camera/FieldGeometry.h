#pragma once
// The field's fixed geometry for the renderer: line markings as ground polygons, goals as
// solids plus net segments, and the barrier boards around the carpet.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "Sim2D/Camera/Solid.h"
#include "Sim2D/FieldDimensions.h"

namespace cuefusion::sim2d {

/// A convex polygon on the ground (z = 0), field frame.
using GroundPolygon = std::vector<Eigen::Vector3d>;

/// Every white line as convex ground polygons, lines centred on their nominal coordinates:
/// boundary, centre line and mark, centre circle (as ring segments), penalty and goal areas,
/// penalty marks.
std::vector<GroundPolygon> fieldLinePolygons(const FieldDimensions& field);

/// One goal: its solids (posts, crossbar, back frame) and its net as 3D segments.
struct GoalGeometry {
  std::vector<Solid> frame;
  std::vector<std::array<Eigen::Vector3d, 2>> net;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
};

/// The goal behind the line at x = side * length / 2 (side = +1 or -1).
GoalGeometry goalGeometry(const FieldDimensions& field, int side);

/// The inner faces of the barrier boards along the carpet edge (empty if the height is 0).
std::vector<Face> barrierFaces(const FieldDimensions& field);

/// Half extents of the carpet (lines plus border).
Eigen::Vector2d carpetHalfExtents(const FieldDimensions& field);

}  // namespace cuefusion::sim2d
