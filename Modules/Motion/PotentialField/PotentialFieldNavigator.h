#pragma once
// The potential-field navigator (paper §4.3) as a library, independent of the blackboard so
// that it can be driven by a module, a test's kinematic loop or a tool.

#include <Eigen/Core>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "Modules/Motion/PotentialField/PotentialFieldParameters.h"

namespace cuefusion {

/// An obstacle as the navigator sees it, in robot coordinates.
struct FieldObstacle {
  int id = 0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();         ///< over ground, robot axes
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();           ///< of position_m
  Eigen::Matrix2d velocity_covariance = Eigen::Matrix2d::Zero();  ///< of velocity_mps
  int updates = 1000;  ///< measurements merged into the track (young tracks may be phantoms)
};

/// A body velocity command in robot coordinates.
struct WalkCommand {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double omega_radps = 0.0;
};

/// Which side of an obstacle the robot passes: left means the obstacle stays on its right.
enum class PassSide { left = 1, right = -1 };

/// What the navigator decided in one step (for tests, logs and the head).
struct NavigationStep {
  WalkCommand command;
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  ///< unit walk direction (zero: none)
  bool arrived = false;
  bool safety_stop = false;  ///< an obstacle is inside the safety radius: backing off
  bool detouring = false;    ///< aiming past a blocking cluster's edge
  bool escaping = false;     ///< stagnation detected: escape rotation active
  bool evading = false;      ///< the velocity filter chose another velocity than the field's
  /// Predicted time to the first contact at the chosen velocity (infinity: none in the horizon).
  double time_to_contact_s = std::numeric_limits<double>::infinity();
};

/// An obstacle as the velocity filter predicts it: constant velocity, contact distance.
struct PredictedObstacle {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< robot frame
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  double contact_distance_m = 0.0;  ///< centre distance that counts as contact
  /// The contact distance grows by this per second of prediction: the track's velocity is
  /// uncertain, so where it can be spreads with time (0: a certain velocity).
  double growth_mps = 0.0;
};

/// Time until a robot walking at `velocity` comes within the contact distance of `o` (both
/// at constant velocity, the distance growing at o.growth_mps); 0 if it is within it and
/// closing, infinity if that never happens.
double timeToContact(const PredictedObstacle& o, const Eigen::Vector2d& velocity);

/// Scales (vx, vy, omega) uniformly into the walking engine's ellipsoid
/// (vx/ax)^2 + (vy/ay)^2 + (omega/aw)^2 <= 1, ax depending on the sign of vx.
WalkCommand clipToWalkLimits(const WalkCommand& command, const PotentialFieldParameters& p);

/// Attraction to a target, repulsion from inflated obstacles, detours past blocking clusters
/// on a committed side, back-off inside the safety radius and escape from stagnation.
/// Keeps state between steps (committed sides, progress history); deterministic.
class PotentialFieldNavigator {
 public:
  /// One control step at time_s towards target_robot (robot frame); heading_rad is the
  /// robot's heading in any fixed frame (it keeps the smoothed facing direction still while
  /// the robot turns).
  NavigationStep step(const PotentialFieldParameters& p, double time_s,
                      const Eigen::Vector2d& target_robot, double speed_fraction,
                      const std::vector<FieldObstacle>& obstacles, double heading_rad = 0.0);

  /// The back-off (or stop) when an obstacle is inside the safety radius, else nothing; also
  /// for a robot that stands.
  [[nodiscard]] std::optional<NavigationStep> safetyBackOff(
      const PotentialFieldParameters& p, const std::vector<FieldObstacle>& obstacles) const;

  /// One step of a robot that is to stand: the safety back-off if an obstacle is inside the
  /// safety radius, else standing; either way through the velocity filter, so that a standing
  /// robot also steps out of an approaching obstacle's path. With stand_turn_radps, a robot
  /// left standing still turns to look where nobody has for long (direction_unseen_s as
  /// TrackedObstacles reports it; empty: unknown).
  NavigationStep stand(const PotentialFieldParameters& p,
                       const std::vector<FieldObstacle>& obstacles,
                       std::span<const double> direction_unseen_s = {});

  /// Forgets progress history and escapes (committed sides are kept: they are about
  /// obstacles, not about the target).
  void resetProgress();

  /// The committed side for obstacle `id`, if any.
  [[nodiscard]] std::optional<PassSide> committedSide(int id) const;
  /// How often an obstacle's committed side was overwritten by the other one.
  [[nodiscard]] int sideChanges() const { return side_changes_; }
  /// How many escapes were started.
  [[nodiscard]] int escapes() const { return escapes_; }
  /// Obstacles skipped because of non-finite values.
  [[nodiscard]] long rejectedObstacles() const { return rejected_obstacles_; }

 private:
  struct Disc {
    int id;
    Eigen::Vector2d centre;
    double radius;  ///< robot radius + margin + effective obstacle radius
    bool predicted;
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< significant velocity (present disc)
    double base_radius = 0.0;                            ///< radius without approach inflation
  };
  void predict(const PotentialFieldParameters& p, const std::vector<FieldObstacle>& obstacles);
  std::vector<Disc> makeDiscs(const PotentialFieldParameters& p,
                              const std::vector<FieldObstacle>& obstacles);
  void releaseSides(const PotentialFieldParameters& p, const Eigen::Vector2d& target_robot);
  double detourOffset(const PotentialFieldParameters& p, double target_angle,
                      double target_distance, bool& detouring);
  void updateStagnation(const PotentialFieldParameters& p, double time_s, double distance);
  void commit(int id, PassSide side);
  /// The velocity filter: the sampled velocity (within the ellipse left by omega, scaled by
  /// speed) nearest to `wanted` with the smallest predicted-contact penalty.
  Eigen::Vector2d filterVelocity(const PotentialFieldParameters& p, const Eigen::Vector2d& wanted,
                                 double omega, double speed, NavigationStep& result) const;

  /// A standing robot's turn rate (PotentialFieldParameters::stand_turn_radps).
  [[nodiscard]] static double standTurn(const PotentialFieldParameters& p,
                                        std::span<const double> direction_unseen_s);

  std::vector<Disc> discs_;
  std::vector<PredictedObstacle> predicted_;
  std::map<int, PassSide> sides_;
  std::deque<std::pair<double, double>> progress_;  ///< (time, target distance)
  std::optional<double> escape_until_s_;
  double last_escape_end_s_ = -1e9;
  PassSide escape_side_ = PassSide::left;
  std::optional<double> facing_rad_;  ///< smoothed direction to face (fixed frame)
  double last_step_s_ = -1e9;
  int side_changes_ = 0;
  int escapes_ = 0;
  long rejected_obstacles_ = 0;
};

}  // namespace cuefusion
