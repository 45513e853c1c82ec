#include "Modules/Motion/PotentialField/PotentialFieldNavigator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "Framework/Math/CovarianceMath.h"
#include "Framework/Math/DirectionSectors.h"
#include "Framework/Math/Pose2DMath.h"

namespace cuefusion {

namespace {

constexpr double kPi = std::numbers::pi;
/// Speeds below this are standing still.
constexpr double kMovingMps = 0.02;

bool young(const FieldObstacle& o, const PotentialFieldParameters& p) {
  return o.updates < p.min_track_updates;
}

bool finite(const FieldObstacle& o) {
  return o.position_m.allFinite() && o.velocity_mps.allFinite() && o.covariance.allFinite() &&
         o.velocity_covariance.allFinite();
}

/// Noisy track velocities: only the part that stands out of the std counts, and that is
/// clipped to what a walking robot can do.
Eigen::Vector2d significantVelocity(const FieldObstacle& o, const PotentialFieldParameters& p) {
  const double raw_speed = o.velocity_mps.norm();
  if (raw_speed <= 1e-9) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d along = o.velocity_mps / raw_speed;
  const double std = std::sqrt(std::max(0.0, along.dot(o.velocity_covariance * along)));
  const double speed =
      std::min(std::max(0.0, raw_speed - p.velocity_sigmas * std), p.max_obstacle_speed_mps);
  return o.velocity_mps * (speed / raw_speed);
}

Eigen::Vector2d unit(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

/// Angular extent (relative to `reference_rad`) of a disc seen from the robot, clipped to
/// the half-plane ahead (what lies behind cannot block and must not wrap a cluster around).
std::optional<std::pair<double, double>> extent(const Eigen::Vector2d& centre, double radius,
                                                double reference_rad) {
  const double distance = centre.norm();
  const double middle = normalizeAngle(std::atan2(centre.y(), centre.x()) - reference_rad);
  const double half = distance <= radius ? kPi / 2.0 : std::asin(radius / distance);
  const double low = std::max(middle - half, -kPi / 2.0);
  const double high = std::min(middle + half, kPi / 2.0);
  if (low >= high) return std::nullopt;
  return std::pair{low, high};
}

}  // namespace

namespace {

/// The walk-limit ellipse's norm of a planar velocity direction: a unit direction d can be
/// walked at 1 / walkEllipseNorm(d) m/s (without turning).
double walkEllipseNorm(const Eigen::Vector2d& d, const PotentialFieldParameters& p) {
  const double ax = d.x() >= 0.0 ? p.max_forward_mps : p.max_backward_mps;
  return std::sqrt(std::pow(d.x() / ax, 2) + std::pow(d.y() / p.max_sideways_mps, 2));
}

/// |p + w t|^2 - (R + s t)^2 = a t^2 + 2 b t + c for the relative motion w of `o` against a
/// robot at `velocity` (s: the contact distance's growth).
struct ContactQuadratic {
  double a, b, c;
};

ContactQuadratic contactQuadratic(const PredictedObstacle& o, const Eigen::Vector2d& velocity) {
  const Eigen::Vector2d w = o.velocity_mps - velocity;  // the obstacle's motion relative to us
  const double r = o.contact_distance_m;
  const double s = std::max(0.0, o.growth_mps);
  return {w.squaredNorm() - s * s, o.position_m.dot(w) - r * s, o.position_m.squaredNorm() - r * r};
}

}  // namespace

double timeToContact(const PredictedObstacle& o, const Eigen::Vector2d& velocity) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const auto [a, b, c] = contactQuadratic(o, velocity);
  if (c <= 0.0) return b < 0.0 ? 0.0 : kNever;  // within: closing is contact now
  if (a >= 0.0 && b >= 0.0) return kNever;      // moving apart faster than it spreads
  if (std::abs(a) <= 1e-12) return b < 0.0 ? -c / (2.0 * b) : kNever;
  const double discriminant = b * b - a * c;
  if (discriminant <= 0.0) return kNever;  // passes outside
  // a > 0: the first of two positive roots; a < 0 (spreading faster than it moves): the
  // only positive one. Both are (-b - sqrt) / a.
  return (-b - std::sqrt(discriminant)) / a;
}

WalkCommand clipToWalkLimits(const WalkCommand& c, const PotentialFieldParameters& p) {
  if (!std::isfinite(c.vx_mps) || !std::isfinite(c.vy_mps) || !std::isfinite(c.omega_radps))
    return {};
  const double ax = c.vx_mps >= 0.0 ? p.max_forward_mps : p.max_backward_mps;
  const double e = std::pow(c.vx_mps / ax, 2) + std::pow(c.vy_mps / p.max_sideways_mps, 2) +
                   std::pow(c.omega_radps / p.max_turn_radps, 2);
  if (e <= 1.0) return c;
  const double s = 1.0 / std::sqrt(e);
  return {c.vx_mps * s, c.vy_mps * s, c.omega_radps * s};
}

void PotentialFieldNavigator::resetProgress() {
  progress_.clear();
  escape_until_s_.reset();
}

std::optional<PassSide> PotentialFieldNavigator::committedSide(int id) const {
  auto it = sides_.find(id);
  if (it == sides_.end()) return std::nullopt;
  return it->second;
}

void PotentialFieldNavigator::commit(int id, PassSide side) {
  auto [it, inserted] = sides_.try_emplace(id, side);
  if (!inserted && it->second != side) {
    ++side_changes_;
    it->second = side;
  }
}

void PotentialFieldNavigator::predict(const PotentialFieldParameters& p,
                                      const std::vector<FieldObstacle>& obstacles) {
  predicted_.clear();
  for (const auto& o : obstacles) {
    if (!finite(o) || young(o, p)) continue;
    const double inflation = std::min(p.max_uncertainty_inflation_m,
                                      p.uncertainty_sigmas * majorAxisSigma(o.covariance));
    // An uncertain velocity: where the obstacle can be spreads with time.
    const double growth =
        std::min(p.vo_max_growth_mps, p.vo_velocity_sigmas * majorAxisSigma(o.velocity_covariance));
    predicted_.push_back({o.position_m, significantVelocity(o, p),
                          p.robot_radius_m + p.obstacle_radius_m + p.vo_margin_m + inflation,
                          growth});
  }
}

Eigen::Vector2d PotentialFieldNavigator::filterVelocity(const PotentialFieldParameters& p,
                                                        const Eigen::Vector2d& wanted, double omega,
                                                        double speed,
                                                        NavigationStep& result) const {
  const double horizon = std::max(p.vo_horizon_s, 0.1);
  // Penalty of a velocity: the soonest predicted contact; while within an obstacle's contact
  // distance and closing, also how fast it closes (so that leaving faster is better).
  auto penalty = [&](const Eigen::Vector2d& v, double& contact_s) {
    contact_s = std::numeric_limits<double>::infinity();
    double closing = 0.0;
    for (const auto& o : predicted_) {
      const double t = timeToContact(o, v);
      contact_s = std::min(contact_s, t);
      if (t <= 0.0) closing = std::max(closing, -o.position_m.normalized().dot(o.velocity_mps - v));
    }
    if (contact_s >= horizon) return 0.0;
    return p.vo_weight_s * (1.0 / std::max(contact_s, 0.05) - 1.0 / horizon) +
           closing / p.max_forward_mps;
  };
  double wanted_contact = 0.0;
  const double wanted_penalty = penalty(wanted, wanted_contact);
  result.time_to_contact_s = wanted_contact;
  if (wanted_penalty <= 0.0) return wanted;

  // Samples: standing, the wanted velocity slowed down, and vo_directions directions at a
  // third, two thirds and all of what the ellipse leaves after omega (times speed).
  const double rotation_share = std::pow(omega / p.max_turn_radps, 2);
  const double left = std::sqrt(std::max(0.0, 1.0 - rotation_share)) * speed;
  std::vector<Eigen::Vector2d> samples{Eigen::Vector2d::Zero(), 0.5 * wanted, 0.25 * wanted};
  const int directions = std::max(4, p.vo_directions);
  for (int k = 0; k < directions; ++k) {
    const Eigen::Vector2d d = unit(2.0 * kPi * k / directions);
    const double reach = left / walkEllipseNorm(d, p);
    for (double share : {1.0 / 3.0, 2.0 / 3.0, 1.0}) samples.push_back(d * (reach * share));
  }
  Eigen::Vector2d best = wanted;
  double best_cost = wanted_penalty;
  double best_contact = wanted_contact;
  for (const auto& v : samples) {
    double contact_s = 0.0;
    const double cost = (v - wanted).norm() / p.max_forward_mps + penalty(v, contact_s);
    if (cost < best_cost - 1e-12) {
      best = v;
      best_cost = cost;
      best_contact = contact_s;
    }
  }
  result.evading = best != wanted;
  result.time_to_contact_s = best_contact;
  return best;
}

NavigationStep PotentialFieldNavigator::stand(const PotentialFieldParameters& p,
                                              const std::vector<FieldObstacle>& obstacles,
                                              std::span<const double> direction_unseen_s) {
  predict(p, obstacles);
  NavigationStep result;
  if (const auto back_off = safetyBackOff(p, obstacles)) result = *back_off;
  const Eigen::Vector2d wanted(result.command.vx_mps, result.command.vy_mps);
  const Eigen::Vector2d v =
      p.velocity_filter ? filterVelocity(p, wanted, 0.0, 1.0, result) : wanted;
  const double turn =
      result.safety_stop || v.norm() >= kMovingMps ? 0.0 : standTurn(p, direction_unseen_s);
  result.command = clipToWalkLimits({v.x(), v.y(), turn}, p);
  return result;
}

double PotentialFieldNavigator::standTurn(const PotentialFieldParameters& p,
                                          std::span<const double> direction_unseen_s) {
  if (p.stand_turn_radps <= 0.0) return 0.0;
  if (direction_unseen_s.empty()) return p.stand_turn_radps;
  const int n = static_cast<int>(direction_unseen_s.size());
  double oldest = p.stand_unseen_after_s;
  std::optional<double> towards;
  for (int k = 0; k < n; ++k) {
    const double age = direction_unseen_s[static_cast<std::size_t>(k)];
    const double bearing = directionSectorCentre(k, n);
    // Ties go to the direction nearer ahead (less to turn).
    if (age > oldest + 1e-9 ||
        (towards && std::abs(age - oldest) <= 1e-9 && std::abs(bearing) < std::abs(*towards))) {
      oldest = age;
      towards = bearing;
    }
  }
  if (!towards) return 0.0;
  return *towards >= 0.0 ? p.stand_turn_radps : -p.stand_turn_radps;
}

std::vector<PotentialFieldNavigator::Disc> PotentialFieldNavigator::makeDiscs(
    const PotentialFieldParameters& p, const std::vector<FieldObstacle>& obstacles) {
  std::vector<Disc> discs;
  for (const auto& o : obstacles) {
    if (!finite(o)) {
      ++rejected_obstacles_;
      continue;
    }
    if (young(o, p)) continue;
    const double distance = o.position_m.norm();
    const Eigen::Vector2d towards =
        distance > 1e-6 ? Eigen::Vector2d(o.position_m / distance) : Eigen::Vector2d::UnitX();
    const double inflation = std::min(p.max_uncertainty_inflation_m,
                                      p.uncertainty_sigmas * majorAxisSigma(o.covariance));
    const Eigen::Vector2d velocity = significantVelocity(o, p);
    // Only the obstacle's own approach counts: the robot's motion is what the field steers.
    const double closing = std::max(0.0, -velocity.dot(towards));
    const double base = p.robot_radius_m + p.clearance_margin_m + p.obstacle_radius_m + inflation;
    discs.push_back(
        {o.id, o.position_m, base + p.approach_time_s * closing, false, velocity, base});
    // A moving obstacle also blocks where it will be until the robot could get there: its
    // swept path, sampled as discs, so that a crossing robot is passed behind.
    if (velocity.norm() < kMovingMps) continue;
    const double until_s =
        std::min(p.prediction_time_s, std::max(0.0, distance - base) / p.max_forward_mps);
    const double step = std::max(p.prediction_step_s, 0.05);  // a zero step would never end
    for (double t = step; t < until_s + step; t += step)
      discs.push_back({o.id, o.position_m + velocity * std::min(t, until_s), base, true,
                       Eigen::Vector2d::Zero(), base});
  }
  return discs;
}

void PotentialFieldNavigator::releaseSides(const PotentialFieldParameters& p,
                                           const Eigen::Vector2d& target_robot) {
  const Eigen::Vector2d ahead = target_robot.norm() > 1e-6
                                    ? Eigen::Vector2d(target_robot.normalized())
                                    : Eigen::Vector2d::UnitX();
  for (auto it = sides_.begin(); it != sides_.end();) {
    bool keep = false;
    for (const auto& d : discs_) {
      if (d.id != it->first || d.predicted) continue;
      const bool passed = d.centre.dot(ahead) < 0.0;
      const bool far = d.centre.norm() - d.radius > p.release_clearance_m;
      keep = !passed && !far;
    }
    it = keep ? std::next(it) : sides_.erase(it);
  }
}

double PotentialFieldNavigator::detourOffset(const PotentialFieldParameters& p, double target_angle,
                                             double target_distance, bool& detouring) {
  // Clusters: discs the robot cannot pass between (their inflated radii overlap).
  const std::size_t n = discs_.size();
  std::vector<std::size_t> cluster(n);
  std::iota(cluster.begin(), cluster.end(), 0);
  auto root = [&](std::size_t i) {
    while (cluster[i] != i) i = cluster[i] = cluster[cluster[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (discs_[i].id == discs_[j].id ||
          (discs_[i].centre - discs_[j].centre).norm() < discs_[i].radius + discs_[j].radius)
        cluster[root(i)] = root(j);

  double offset = 0.0;
  std::optional<PassSide> chosen;
  std::vector<bool> handled(n, false);
  for (int iteration = 0; iteration < 4; ++iteration) {
    // The nearest cluster that blocks the current direction.
    std::optional<std::size_t> blocking;
    double blocking_clearance = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t r = root(i);
      if (r != i || handled[r]) continue;
      double low = kPi, high = -kPi, clearance = 1e9;
      for (std::size_t j = 0; j < n; ++j) {
        if (root(j) != r) continue;
        const auto range = extent(discs_[j].centre, discs_[j].radius, target_angle + offset);
        if (!range) continue;
        low = std::min(low, range->first);
        high = std::max(high, range->second);
        clearance = std::min(clearance, discs_[j].centre.norm() - discs_[j].radius);
      }
      const bool in_way = low < 0.0 && high > 0.0 && clearance < p.detour_lookahead_m &&
                          clearance < target_distance;
      if (in_way && (!blocking || clearance < blocking_clearance)) {
        blocking = r;
        blocking_clearance = clearance;
      }
    }
    if (!blocking) break;
    handled[*blocking] = true;
    double low = kPi, high = -kPi;
    std::optional<PassSide> remembered;
    double remembered_distance = 1e9;
    for (std::size_t j = 0; j < n; ++j) {
      if (root(j) != *blocking) continue;
      if (const auto range = extent(discs_[j].centre, discs_[j].radius, target_angle + offset)) {
        low = std::min(low, range->first);
        high = std::max(high, range->second);
      }
      const auto side = committedSide(discs_[j].id);
      if (side && discs_[j].centre.norm() < remembered_distance) {
        remembered = side;
        remembered_distance = discs_[j].centre.norm();
      }
    }
    // Side: the one already chosen this step (no zig-zag between clusters), else the
    // remembered one (hysteresis), else the escape side while escaping, else the shorter
    // detour (ties go left).
    PassSide side = high <= -low + 1e-3 ? PassSide::left : PassSide::right;
    if (escape_until_s_) side = escape_side_;
    if (remembered) side = *remembered;
    if (chosen) side = *chosen;
    chosen = side;
    for (std::size_t j = 0; j < n; ++j)
      if (root(j) == *blocking) commit(discs_[j].id, side);
    offset += side == PassSide::left ? high + p.edge_offset_rad : low - p.edge_offset_rad;
    offset = std::clamp(offset, -p.max_detour_rad, p.max_detour_rad);
    detouring = true;
  }
  return offset;
}

void PotentialFieldNavigator::updateStagnation(const PotentialFieldParameters& p, double time_s,
                                               double distance) {
  if (escape_until_s_ && time_s >= *escape_until_s_) {
    escape_until_s_.reset();
    last_escape_end_s_ = time_s;
    progress_.clear();
  }
  progress_.emplace_back(time_s, distance);
  while (progress_.size() > 1 && progress_.front().first < time_s - p.stagnation_window_s)
    progress_.pop_front();
  const auto& [oldest_time, oldest_distance] = progress_.front();
  const bool full_window = time_s - oldest_time >= 0.9 * p.stagnation_window_s;
  const bool stuck = oldest_distance - distance < p.stagnation_progress_m;
  if (escape_until_s_ || !full_window || !stuck || distance <= p.slow_down_distance_m) return;
  // Escape towards the side committed for the nearest obstacle; if the last escape ended
  // recently without helping, try the other side.
  PassSide side = PassSide::left;
  double nearest = 1e9;
  for (const auto& d : discs_) {
    const auto committed = committedSide(d.id);
    if (committed && !d.predicted && d.centre.norm() < nearest) {
      nearest = d.centre.norm();
      side = *committed;
    }
  }
  if (time_s - last_escape_end_s_ < p.stagnation_window_s * 1.5)
    side = escape_side_ == PassSide::left ? PassSide::right : PassSide::left;
  escape_side_ = side;
  escape_until_s_ = time_s + p.escape_duration_s;
  ++escapes_;
  progress_.clear();
}

std::optional<NavigationStep> PotentialFieldNavigator::safetyBackOff(
    const PotentialFieldParameters& p, const std::vector<FieldObstacle>& obstacles) const {
  // Back off from everything inside the safety radius (or stop).
  Eigen::Vector2d away = Eigen::Vector2d::Zero();
  for (const auto& o : obstacles) {
    if (!finite(o) || young(o, p)) continue;
    const double distance = o.position_m.norm();
    // Not only what surely moves: a track whose velocity is uncertain may be walking too.
    const bool may_move =
        o.velocity_mps.norm() + majorAxisSigma(o.velocity_covariance) >= kMovingMps;
    const double radius =
        may_move ? std::max(p.safety_radius_m, p.moving_safety_radius_m) : p.safety_radius_m;
    if (distance >= radius) continue;
    const Eigen::Vector2d from =
        distance > 1e-6 ? Eigen::Vector2d(o.position_m / distance) : Eigen::Vector2d::UnitX();
    away -= from * (radius - distance + 1e-3);
  }
  if (away.isZero()) return std::nullopt;
  NavigationStep result;
  result.safety_stop = true;
  result.direction = away.normalized();
  // As fast as the walk goes that way: a walker is outrun only faster than it walks.
  const double speed = p.back_off_at_walk_limit && p.back_off_mps > 0.0
                           ? 1.0 / walkEllipseNorm(result.direction, p)
                           : p.back_off_mps;
  const Eigen::Vector2d v = result.direction * speed;
  result.command = clipToWalkLimits({v.x(), v.y(), 0.0}, p);
  return result;
}

NavigationStep PotentialFieldNavigator::step(const PotentialFieldParameters& p, double time_s,
                                             const Eigen::Vector2d& target_robot,
                                             double speed_fraction,
                                             const std::vector<FieldObstacle>& obstacles,
                                             double heading_rad) {
  NavigationStep result;
  const double dt = time_s - last_step_s_;
  last_step_s_ = time_s;
  discs_ = makeDiscs(p, obstacles);
  releaseSides(p, target_robot);
  const double speed = std::clamp(std::isfinite(speed_fraction) ? speed_fraction : 0.0, 0.0, 1.0);

  if (safetyBackOff(p, obstacles)) {
    progress_.clear();
    return stand(p, obstacles);
  }
  predict(p, obstacles);

  const double distance = target_robot.norm();
  if (!target_robot.allFinite() || distance < p.arrival_distance_m) {
    result.arrived = target_robot.allFinite();
    progress_.clear();
    return result;
  }
  updateStagnation(p, time_s, distance);

  const double target_angle = std::atan2(target_robot.y(), target_robot.x());
  double offset = detourOffset(p, target_angle, distance, result.detouring);
  if (escape_until_s_) {
    result.escaping = true;
    offset += (escape_side_ == PassSide::left ? 1.0 : -1.0) * p.escape_angle_rad;
    offset = std::clamp(offset, -p.max_detour_rad, p.max_detour_rad);
  }
  const double attraction = std::min(1.0, distance / p.slow_down_distance_m);
  const Eigen::Vector2d attraction_direction = unit(target_angle + offset);
  Eigen::Vector2d force = attraction * attraction_direction;
  // The robot's velocity if it followed the attraction (for predicted repulsion).
  const double attraction_reach = 1.0 / walkEllipseNorm(attraction_direction, p);
  const Eigen::Vector2d attraction_velocity =
      attraction_direction * (attraction_reach * attraction * speed);
  for (const auto& d : discs_) {
    if (d.predicted) continue;
    Eigen::Vector2d from = d.centre;  // where the obstacle repels from (robot frame)
    double clearance = d.centre.norm() - d.radius;
    if (p.predicted_repulsion && d.velocity.norm() >= kMovingMps) {
      // Closest approach of the relative motion within the horizon.
      const Eigen::Vector2d w = d.velocity - attraction_velocity;
      const double t = w.squaredNorm() > 1e-12 ? std::clamp(-d.centre.dot(w) / w.squaredNorm(), 0.0,
                                                            std::max(p.vo_horizon_s, 0.0))
                                               : 0.0;
      from = d.centre + w * t;
      if (from.norm() < 1e-6) from = d.centre;
      clearance = from.norm() - d.base_radius;
    }
    if (clearance >= p.influence_clearance_m) continue;
    const double magnitude = std::min(
        p.max_repulsion,
        p.repulsion_gain * (1.0 / std::max(clearance, 1e-2) - 1.0 / p.influence_clearance_m));
    force -= magnitude * from.normalized();
  }
  if (force.norm() < 1e-9) return result;
  result.direction = force.normalized();

  // Turn to face the walk direction, low-pass filtered so that the body (and the camera)
  // does not swing with every change of the field; translation follows the field at once
  // and gets what the ellipsoid leaves.
  const double walk_angle = std::atan2(result.direction.y(), result.direction.x());
  const double facing_offset = std::clamp(normalizeAngle(walk_angle - target_angle),
                                          -p.max_facing_offset_rad, p.max_facing_offset_rad);
  const double wanted = normalizeAngle(heading_rad + target_angle + facing_offset);
  if (!facing_rad_ || dt <= 0.0 || dt > 0.5) {
    facing_rad_ = wanted;
  } else {
    const double share = std::min(1.0, dt / std::max(p.facing_time_constant_s, 1e-3));
    facing_rad_ = normalizeAngle(*facing_rad_ + share * normalizeAngle(wanted - *facing_rad_));
  }
  const double heading_error = normalizeAngle(*facing_rad_ - heading_rad);
  const double max_turn = p.max_turn_share * p.max_turn_radps;
  const double omega = std::clamp(p.turn_gain * heading_error, -max_turn, max_turn);
  const double rotation_share = std::pow(omega / p.max_turn_radps, 2);
  const double along = 1.0 / walkEllipseNorm(result.direction, p);
  const double magnitude =
      along * std::sqrt(std::max(0.0, 1.0 - rotation_share)) * std::min(1.0, force.norm()) * speed;
  Eigen::Vector2d v = result.direction * magnitude;
  double turn = omega;
  if (p.velocity_filter) {
    // A contact predicted soon: no turning, so that all of the ellipse is left for walking.
    v = filterVelocity(p, v, turn, speed, result);
    if (result.evading && result.time_to_contact_s < p.vo_urgent_s) {
      turn = 0.0;
      NavigationStep urgent = result;
      v = filterVelocity(p, result.direction * magnitude, 0.0, speed, urgent);
      result.evading = urgent.evading;
      result.time_to_contact_s = urgent.time_to_contact_s;
    }
  }
  result.command = clipToWalkLimits({v.x(), v.y(), turn}, p);
  return result;
}

}  // namespace cuefusion
