#include "Modules/Modeling/Tracking/ObstacleKalmanFilter.h"

#include <Eigen/Dense>
#include <cmath>

namespace cuefusion {

ObstacleKalmanFilter::ObstacleKalmanFilter(const Eigen::Vector2d& position_m,
                                           const Eigen::Matrix2d& position_cov,
                                           double velocity_std_mps) {
  state_ << position_m, 0.0, 0.0;
  covariance_.setZero();
  covariance_.topLeftCorner<2, 2>() = position_cov;
  covariance_.bottomRightCorner<2, 2>() =
      Eigen::Matrix2d::Identity() * velocity_std_mps * velocity_std_mps;
}

void ObstacleKalmanFilter::predict(const Pose2D& odometry_delta, double dt_s,
                                   const ObstacleProcessNoise& noise) {
  const double dt = std::max(dt_s, 0.0);
  // p_new = R^T (p_old - t) + dt R^T v_old,  v_new = R^T v_old.
  const Eigen::Matrix2d rt = Eigen::Rotation2Dd(-odometry_delta.rotation_rad).toRotationMatrix();
  Matrix4 f = Matrix4::Zero();
  f.topLeftCorner<2, 2>() = rt;
  f.topRightCorner<2, 2>() = dt * rt;
  f.bottomRightCorner<2, 2>() = rt;
  Vector4 shifted = state_;
  shifted.head<2>() -= odometry_delta.translation_m;
  state_ = f * shifted;

  // Continuous white-noise acceleration, discretised; plus odometry uncertainty, which moves
  // every obstacle by the error of the robot's own motion estimate.
  const double q = noise.acceleration_std_mps2 * noise.acceleration_std_mps2;
  Matrix4 process = Matrix4::Zero();
  process.topLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() * q * dt * dt * dt / 3.0;
  process.topRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * q * dt * dt / 2.0;
  process.bottomLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() * q * dt * dt / 2.0;
  process.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * q * dt;
  const double translation_std =
      noise.odometry_noise_fraction * odometry_delta.translation_m.norm() +
      noise.odometry_rotation_noise_fraction * std::abs(odometry_delta.rotation_rad) *
          state_.head<2>().norm();
  process.topLeftCorner<2, 2>() += Eigen::Matrix2d::Identity() * translation_std * translation_std;
  covariance_ = f * covariance_ * f.transpose() + process;
}

double ObstacleKalmanFilter::mahalanobisSquared(const Eigen::Vector2d& z,
                                                const Eigen::Matrix2d& r) const {
  const Eigen::Vector2d innovation = z - position();
  const Eigen::Matrix2d s = positionCovariance() + r;
  return innovation.dot(s.ldlt().solve(innovation));
}

void ObstacleKalmanFilter::updatePosition(const Eigen::Vector2d& z, const Eigen::Matrix2d& r) {
  update(0, z, r);
}

namespace {

using Vector4 = ObstacleKalmanFilter::Vector4;
using Matrix4 = ObstacleKalmanFilter::Matrix4;

/// A range measurement linearised at the state: the Jacobian of |p| (the unit vector to the
/// obstacle; x when at 0), the innovation and its variance.
struct RangeInnovation {
  Eigen::Matrix<double, 1, 4> h = Eigen::Matrix<double, 1, 4>::Zero();
  double innovation = 0.0;
  double s = 0.0;
};

RangeInnovation rangeInnovation(const Vector4& state, const Matrix4& covariance, double range_m,
                                double r) {
  RangeInnovation out;
  const double range = state.head<2>().norm();
  if (range > 1e-9)
    out.h.head<2>() = state.head<2>().transpose() / range;
  else
    out.h(0, 0) = 1.0;
  out.innovation = range_m - range;
  out.s = (out.h * covariance * out.h.transpose())(0, 0) + r;
  return out;
}

/// State and Joseph-form covariance update with a gain (the Joseph form keeps the covariance
/// symmetric positive definite), for measurements of any dimension M.
template <int M>
void correct(Vector4& state, Matrix4& covariance, const Eigen::Matrix<double, 4, M>& gain,
             const Eigen::Matrix<double, M, 4>& h, const Eigen::Matrix<double, M, 1>& innovation,
             const Eigen::Matrix<double, M, M>& r) {
  state += gain * innovation;
  const Matrix4 i_kh = Matrix4::Identity() - gain * h;
  covariance = i_kh * covariance * i_kh.transpose() + gain * r * gain.transpose();
  covariance = 0.5 * (covariance + covariance.transpose());
}

}  // namespace

double ObstacleKalmanFilter::rangeMahalanobisSquared(double range_m, double r) const {
  const RangeInnovation m = rangeInnovation(state_, covariance_, range_m, r);
  return m.innovation * m.innovation / m.s;
}

void ObstacleKalmanFilter::updateRange(double range_m, double r) {
  const RangeInnovation m = rangeInnovation(state_, covariance_, range_m, r);
  const Vector4 gain = covariance_ * m.h.transpose() / m.s;
  correct<1>(state_, covariance_, gain, m.h, Eigen::Matrix<double, 1, 1>(m.innovation),
             Eigen::Matrix<double, 1, 1>(r));
}

void ObstacleKalmanFilter::updateVelocity(const Eigen::Vector2d& v, const Eigen::Matrix2d& r) {
  update(2, v, r);
}

void ObstacleKalmanFilter::update(int offset, const Eigen::Vector2d& z, const Eigen::Matrix2d& r) {
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, offset) = 1.0;
  h(1, offset + 1) = 1.0;
  const Eigen::Vector2d innovation = z - h * state_;
  const Eigen::Matrix2d s = h * covariance_ * h.transpose() + r;
  const Eigen::Matrix<double, 4, 2> gain = covariance_ * h.transpose() * s.inverse();
  correct<2>(state_, covariance_, gain, h, innovation, r);
}

void ObstacleKalmanFilter::resetVelocity(double velocity_std_mps) {
  state_.tail<2>().setZero();
  covariance_.topRightCorner<2, 2>().setZero();
  covariance_.bottomLeftCorner<2, 2>().setZero();
  covariance_.bottomRightCorner<2, 2>() =
      Eigen::Matrix2d::Identity() * velocity_std_mps * velocity_std_mps;
}

void ObstacleKalmanFilter::clampSpeed(double max_speed_mps) {
  const double speed = state_.tail<2>().norm();
  if (speed > max_speed_mps && speed > 0.0) state_.tail<2>() *= max_speed_mps / speed;
}

}  // namespace cuefusion
