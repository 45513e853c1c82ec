#include "Sim2D/Sensors/SonarSimulator.h"

#include <cmath>
#include <limits>

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion::sim2d {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Closest fixture along a ray, skipping the sensing robot and the ball.
class NearestHit : public b2RayCastCallback {
 public:
  NearestHit(const PhysicsWorld& world, int robot_id) : world_(world), robot_id_(robot_id) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2& /*point*/, const b2Vec2& /*normal*/,
                      float fraction) override {
    const Entity e = world_.entityOf(fixture);
    if (e.kind == EntityKind::ball || (e.kind == EntityKind::robot && e.id == robot_id_))
      return -1.0F;  // ignore this fixture, continue
    if (fraction < fraction_) fraction_ = fraction;
    return fraction;  // clip the ray: only nearer hits are reported from now on
  }
  [[nodiscard]] float fraction() const { return fraction_; }

 private:
  const PhysicsWorld& world_;
  int robot_id_;
  float fraction_ = 2.0F;
};

}  // namespace

double SonarSimulator::trueRange(const PhysicsWorld& world, int robot_id, const Pose2D& pose,
                                 double axis_rad) const {
  const Eigen::Vector2d origin = transformPoint(pose, {settings_.mount_forward_m, 0.0});
  const int n = settings_.rays_per_cone;
  // Rotate one direction by a fixed step instead of a sin/cos per ray.
  const double step = n == 1 ? 0.0 : settings_.cone_width_rad / (n - 1);
  const double first =
      pose.rotation_rad + axis_rad - (n == 1 ? 0.0 : 0.5 * settings_.cone_width_rad);
  const Eigen::Rotation2Dd turn(step);
  Eigen::Vector2d direction(std::cos(first), std::sin(first));
  const b2Vec2 start(static_cast<float>(origin.x()), static_cast<float>(origin.y()));
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i, direction = turn * direction) {
    const Eigen::Vector2d end = origin + settings_.max_range_m * direction;
    NearestHit hit(world, robot_id);
    world.world().RayCast(&hit, start,
                          b2Vec2(static_cast<float>(end.x()), static_cast<float>(end.y())));
    if (hit.fraction() <= 1.0F)
      nearest = std::min(nearest, static_cast<double>(hit.fraction()) * settings_.max_range_m);
  }
  return std::isfinite(nearest) ? nearest : kNaN;
}

double SonarSimulator::corrupt(double range_m) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Always draw the same number of values so one reading's fate does not shift the stream.
  const double dropout = unit(rng_);
  const double false_echo = unit(rng_);
  const double false_range = unit(rng_);
  const double noise = normal_(rng_);
  if (dropout < settings_.dropout_probability) return kNaN;
  if (false_echo < settings_.false_echo_probability)
    return settings_.min_range_m +
           false_range * (settings_.false_echo_max_m - settings_.min_range_m);
  if (std::isnan(range_m)) return settings_.no_echo_reading_m;
  const double measured = range_m + settings_.noise_sigma_m * noise;
  if (measured > settings_.max_range_m) return settings_.no_echo_reading_m;
  // A sonar cannot measure nearer than its blind zone: it reports the blind-zone edge.
  return std::max(measured, settings_.min_range_m);
}

SonarData SonarSimulator::measure(const PhysicsWorld& world, int robot_id, const Pose2D& pose) {
  SonarData data;
  data.left_distance_m = corrupt(trueRange(world, robot_id, pose, settings_.left_axis_rad));
  data.right_distance_m = corrupt(trueRange(world, robot_id, pose, settings_.right_axis_rad));
  data.updated = true;
  return data;
}

}  // namespace cuefusion::sim2d
