#pragma once
// A linear Kalman filter for one obstacle in robot coordinates: state (x, y, vx, vy), where
// the velocity is the obstacle's own motion (the robot's motion is removed by re-expressing
// the state in the new robot frame at every prediction).

#include <Eigen/Core>

#include "Representations/Pose2D.h"

namespace cuefusion {

/// Process noise of the constant-velocity model.
struct ObstacleProcessNoise {
  double acceleration_std_mps2 = 0.5;              ///< white-noise acceleration of the obstacle
  double odometry_noise_fraction = 0.05;           ///< position std added per metre of robot motion
  double odometry_rotation_noise_fraction = 0.05;  ///< ... and per radian of rotation, times range
};

/// Kalman filter state and covariance of one obstacle.
class ObstacleKalmanFilter {
 public:
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;

  ObstacleKalmanFilter() = default;
  /// A new track at `position_m` with its covariance; velocity zero with std velocity_std_mps.
  ObstacleKalmanFilter(const Eigen::Vector2d& position_m, const Eigen::Matrix2d& position_cov,
                       double velocity_std_mps);

  /// Moves the state into the robot frame after `odometry_delta` (the new robot pose in the old
  /// robot frame, Pose2DMath relative(old, new)) and advances it by dt_s at constant velocity.
  void predict(const Pose2D& odometry_delta, double dt_s, const ObstacleProcessNoise& noise);

  /// Squared Mahalanobis distance of a position measurement with covariance r.
  [[nodiscard]] double mahalanobisSquared(const Eigen::Vector2d& z, const Eigen::Matrix2d& r) const;
  /// Measurement update with a position z (robot frame) and its covariance r.
  void updatePosition(const Eigen::Vector2d& z, const Eigen::Matrix2d& r);
  /// Squared Mahalanobis distance of a range measurement (distance of the obstacle's centre)
  /// with variance r.
  [[nodiscard]] double rangeMahalanobisSquared(double range_m, double r) const;
  /// Extended-Kalman update with a range only (a sonar echo: its bearing is only a cone).
  void updateRange(double range_m, double r);
  /// Measurement update with a velocity observation (e.g. from corrected positions).
  void updateVelocity(const Eigen::Vector2d& v, const Eigen::Matrix2d& r);

  [[nodiscard]] Eigen::Vector2d position() const { return state_.head<2>(); }
  [[nodiscard]] Eigen::Vector2d velocity() const { return state_.tail<2>(); }
  [[nodiscard]] Eigen::Matrix2d positionCovariance() const {
    return covariance_.topLeftCorner<2, 2>();
  }
  [[nodiscard]] Eigen::Matrix2d velocityCovariance() const {
    return covariance_.bottomRightCorner<2, 2>();
  }
  [[nodiscard]] const Vector4& state() const { return state_; }
  [[nodiscard]] const Matrix4& covariance() const { return covariance_; }
  /// Limits the speed (a walking robot is not faster than this), keeping the direction.
  void clampSpeed(double max_speed_mps);
  /// Forgets the velocity: zero with the given std, uncorrelated with the position (a track
  /// re-acquired after a long gap must not turn the gap's prediction error into a speed).
  void resetVelocity(double velocity_std_mps);

 private:
  /// Joint update with z = H x + noise(r); H selects rows `offset`, `offset + 1`.
  void update(int offset, const Eigen::Vector2d& z, const Eigen::Matrix2d& r);
  Vector4 state_ = Vector4::Zero();
  Matrix4 covariance_ = Matrix4::Identity();
};

}  // namespace cuefusion
