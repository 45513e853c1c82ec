#pragma once
// An upright NAO-like figure built from convex solids: white/grey body, team-coloured head
// band and crown, shoulders, upper arms and chest patch (the paper's marker pattern). Front,
// side and back differ: visor, eyes and chest patch in front, ears at the sides, backpack and
// head panel at the back.

#include <vector>

#include "Sim2D/Camera/RenderScene.h"
#include "Sim2D/Camera/Solid.h"

namespace cuefusion::sim2d {

/// BGR colour of a team's marker parts.
cv::Vec3f teamColor(TeamColor team);

/// The colour class of a team's marker parts.
ColorClass teamColorClass(TeamColor team);

/// Appends the robot's solids (field frame) to `solids`.
void appendRobotFigure(const RenderRobot& robot, std::vector<Solid>& solids);

/// Radius of a circle around the figure's footprint (metres).
double robotFootprintRadius(const RenderRobot& robot);

}  // namespace cuefusion::sim2d
