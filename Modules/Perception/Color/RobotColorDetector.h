#pragma once
// Scheme VC's robot detector: groups red or blue part regions (head, shoulders, chest, arms)
// that belong to one robot, checks them against white body pixels around them, and turns the
// robot's image box into distance (known height against height in pixels) and bearing.

#include <Eigen/Geometry>
#include <vector>

#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/ColorSegmentation.h"
#include "Representations/Perception/ImageObstacle.h"

namespace cuefusion {

/// Parameters of the VC robot detector.
struct RobotColorDetectorParameters {
  int min_part_pixels = 12;       ///< smaller red/blue regions are noise
  double group_gap_factor = 1.5;  ///< parts join when closer than this x the larger part
  int min_group_gap_px = 4;
  int min_group_pixels = 30;         ///< coloured pixels of one robot
  double white_search_factor = 2.5;  ///< body search below the parts, x the group height
  double min_white_ratio = 0.5;      ///< white body pixels per coloured pixel
  double robot_height_m = 0.58;
  double robot_width_m = 0.30;  ///< used when neither end gives a distance (both cut off)
  /// Width of a robot as the camera sees it, averaged over the directions it is seen from
  /// (rendered NAOs: 0.24 m, 0.20-0.27 m); places the centre of a robot cut off by the
  /// image's side (0: the visible box's centre).
  double robot_mean_width_m = 0.24;
  int border_margin_px = 1;  ///< a box this close to the border counts as clipped
  /// Geometric plausibility (as the known robot size allows): when the feet and the head are
  /// both in the image, the distance from the box's height and the feet's ground distance
  /// must agree within this factor; when one end is cut off, the visible part may not be
  /// taller than a whole robot at the other end's distance by more than it. 0 switches the
  /// check off.
  double max_distance_disagreement = 2.0;
  double max_width_m = 1.0;  ///< box width at its distance; wider is not one robot (0: off)
  template <class V>
  void visit(V& v) {
    v("min_part_pixels", min_part_pixels);
    v("group_gap_factor", group_gap_factor);
    v("min_group_gap_px", min_group_gap_px);
    v("min_group_pixels", min_group_pixels);
    v("white_search_factor", white_search_factor);
    v("min_white_ratio", min_white_ratio);
    v("robot_height_m", robot_height_m);
    v("robot_width_m", robot_width_m);
    v("robot_mean_width_m", robot_mean_width_m);
    v("border_margin_px", border_margin_px);
    v("max_distance_disagreement", max_distance_disagreement);
    v("max_width_m", max_width_m);
  }
};

/// Robots found in a segmentation (box, distance, bearing; score = coloured pixels).
/// Candidates that fail the geometric plausibility check are dropped and, when `implausible`
/// is given, counted there.
std::vector<ImageObstacle> detectColorRobots(const RobotColorDetectorParameters& parameters,
                                             const ColorSegmentation& segmentation,
                                             const Eigen::Isometry3d& camera_to_robot,
                                             const CameraInfo& info, long* implausible = nullptr);

}  // namespace cuefusion
