#pragma once
#include <Eigen/Core>
#include <vector>

#include "Framework/Representation.h"
#include "Representations/Pose2D.h"

namespace cuefusion {

/// One obstacle as the simulator knows it, relative to the robot this ground truth is for.
struct GroundTruthObstacle {
  int id = 0;                                              ///< simulator body id (robots: robot id)
  bool is_robot = true;                                    ///< robot or static obstacle
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();    ///< robot frame
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();  ///< robot frame
  double radius_m = 0.0;                                   ///< footprint radius
  double distance_m = 0.0;                                 ///< to the obstacle's centre
  double bearing_rad = 0.0;
  bool in_view = false;  ///< some part visible in this frame's image
  int box_x_px = 0;      ///< visible image box (in_view only)
  int box_y_px = 0;
  int box_width_px = 0;
  int box_height_px = 0;
  double visible_fraction = 0.0;  ///< visible pixels / pixels without occlusion and clipping
};

/// Simulator truth for one robot this cycle (boundary representation, Sim2D only).
struct GroundTruth {
  bool valid = false;
  Pose2D robot_pose;  ///< field frame
  std::vector<GroundTruthObstacle> obstacles;
};

CUEFUSION_REPRESENTATION(GroundTruth);

}  // namespace cuefusion
