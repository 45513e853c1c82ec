#pragma once
// Temporal cues (paper §3.4, Eq. 4): the distance to an obstacle from two bearings taken at
// two robot positions, corrected for the obstacle's own motion in between.
//
// Frames (see docs/fusion.md): Eq. 4 is evaluated in the "motion frame" at the current robot
// position B, whose x axis points along the robot's displacement from A to B (length b) and
// whose y axis is 90 degrees to the left. Bearings there are measured from the direction of
// motion, left-positive. The paper's obstacle motion (x, y) is x = motion towards the robot
// along the direction of travel (= -m_x in the motion frame) and y = lateral motion (= m_y).

#include <Eigen/Core>

#include "Representations/Pose2D.h"

namespace cuefusion {

/// A bearing to an obstacle taken from one robot position (odometry frame pose).
struct BearingObservation {
  Pose2D odometry;           ///< accumulated odometry pose of the robot when measured
  double bearing_rad = 0.0;  ///< in that robot frame, left-positive
  double time_s = 0.0;
};

/// When the geometry is too weak to triangulate.
struct TriangulationLimits {
  double min_baseline_m = 0.05;     ///< robot displacement b
  double min_parallax_rad = 0.035;  ///< |theta_n - theta_n-1| in the motion frame
  double max_distance_m = 10.0;
};

/// Why a triangulation was (not) used.
enum class TriangulationStatus { ok, short_baseline, small_parallax, behind, out_of_range };

/// The outcome of Eq. 4.
struct Triangulation {
  TriangulationStatus status = TriangulationStatus::short_baseline;
  double distance_m = 0.0;                               ///< from the current robot position
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< current robot frame
  double h2_m = 0.0;        ///< Eq. 4's h2: distance from the line of motion (signed, left +)
  double baseline_m = 0.0;  ///< b
  double parallax_rad = 0.0;
  [[nodiscard]] bool valid() const { return status == TriangulationStatus::ok; }
};

/// Eq. 4 exactly as printed: h2 = tan(θn) (tan(θn-1) b + tan(θn-1) x + y) / (tan(θn) - tan(θn-1)).
double equation4H2(double theta_previous_rad, double theta_now_rad, double baseline_m,
                   double toward_motion_m, double lateral_motion_m);

/// Triangulates from two observations of one obstacle; `obstacle_motion_m` is the obstacle's
/// displacement between them, expressed in the current robot frame. Uses Eq. 4 multiplied
/// through by cos θn cos θn-1 (the same solution, finite also at bearings of ±90 degrees).
Triangulation triangulate(const BearingObservation& previous, const BearingObservation& current,
                          const Eigen::Vector2d& obstacle_motion_m,
                          const TriangulationLimits& limits = {});

/// Standard deviation of a triangulated distance from the bearing std of each observation,
/// the std of the obstacle motion (per axis), of the baseline and of the odometry's rotation
/// between the two observations (it adds to the previous bearing once that is rotated into the
/// current frame); first-order propagation.
double triangulationDistanceStd(const BearingObservation& previous,
                                const BearingObservation& current,
                                const Eigen::Vector2d& obstacle_motion_m, double bearing_std_rad,
                                double motion_std_m, double baseline_std_m,
                                double rotation_std_rad = 0.0);

}  // namespace cuefusion
