#include "Modules/Modeling/ObstacleModel/ObstacleModel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

#include "Framework/Error.h"
#include "Framework/Math/CovarianceMath.h"
#include "Framework/Math/Pose2DMath.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

void ObstacleModel::start(const ModuleContext& context) {
  for (const auto& [key, value] : {std::pair{"merge_gate", params.merge_gate},
                                   std::pair{"merge_extent_std_m", params.merge_extent_std_m}})
    if (!(value >= 0.0 && std::isfinite(value)))
      throw Error(std::string("ObstacleModel ") + key + ": " + std::to_string(value) +
                  " (0 or more, finite)");
  if (params.error_models_file.empty()) {
    models_ = SchemeErrorModels::paperDefaults();
    return;
  }
  const auto path = context.paths.learned(params.error_models_file);
  if (!std::filesystem::exists(path))
    throw ConfigError(path.string(), 0, "",
                      "learned error models not found (run `cuefusion learn error-models`)");
  models_ = loadErrorModels(path.string());
}

void ObstacleModel::addMeasurement(Scheme scheme, double distance_m, double bearing_rad,
                                   bool bearing_known, double cone_half_width_rad, int& dropped,
                                   bool distance_is_upper_bound) {
  if (!std::isfinite(distance_m) || !std::isfinite(bearing_rad) || distance_m <= 0.0 ||
      distance_m > params.max_distance_m) {
    ++dropped;
    return;
  }
  const SchemeErrorModel& model = models_[scheme];
  SchemeMeasurement m;
  m.scheme = scheme;
  m.bearing_rad = bearing_rad;
  m.bearing_known = bearing_known && model.bearing.has_value();
  m.cone_half_width_rad = cone_half_width_rad;
  if (distance_is_upper_bound) {
    // Somewhere between touching and the bound, uniformly: mean and mean absolute error. The
    // sonar reads the nearest surface; its learned offset takes that to the centre.
    const double nearest = params.upper_bound_min_distance_m;
    const double bound = scheme == Scheme::us ? distance_m - model.distance.offset : distance_m;
    const double farthest = std::max(bound, nearest);
    m.distance_m = 0.5 * (nearest + farthest);
    m.distance_error_m = std::max(0.25 * (farthest - nearest), model.distance.min_error);
  } else {
    m.distance_m = distance_m - model.distance.offset;  // remove the learned bias
    m.distance_error_m = model.distance.predict(distance_m, bearing_rad);
  }
  if (m.bearing_known) {
    m.bearing_rad = normalizeAngle(bearing_rad - model.bearing->offset);
    m.bearing_error_rad = model.bearing->predict(distance_m, bearing_rad);
  } else {
    m.bearing_error_rad = cone_half_width_rad / std::sqrt(3.0);
  }
  if (!(m.distance_m >= params.min_distance_m)) {
    ++dropped;
    return;
  }
  measurements_.push_back(m);
}

bool ObstacleModel::contradictedBySonar(const SchemeMeasurement& m) const {
  if (!params.sonar_free_space || m.scheme == Scheme::us || !m.bearing_known) return false;
  const double std = params.abs_error_to_std * m.distance_error_m;
  const double nearest_surface_m =
      m.distance_m - params.obstacle_radius_m + params.sonar_contradiction_sigmas * std;
  // The obstacle's body must reach this far into the cone for the sonar to surely see it.
  const double inside = sonar->cone_half_width_rad + angularHalfWidth(m.distance_m) -
                        params.sonar_free_cone_margin_rad;
  auto contradicts = [&](double axis_rad, double free_m) {
    const double trusted = std::min(free_m, params.sonar_free_trust_m);
    return std::abs(normalizeAngle(m.bearing_rad - axis_rad)) <= inside &&
           nearest_surface_m < trusted - params.sonar_contradiction_margin_m;
  };
  return contradicts(sonar->left_axis_rad, sonar->left_free_m) ||
         contradicts(sonar->right_axis_rad, sonar->right_free_m);
}

void ObstacleModel::collectMeasurements(int& dropped, int& contradicted) {
  measurements_.clear();
  if (sonar->valid) {
    // Both cones heard it: it lies in their union, symmetric about the bearing between them.
    const double half =
        sonar->side == SonarObstaclePercept::Side::both
            ? 0.5 * (sonar->left_axis_rad - sonar->right_axis_rad) + sonar->cone_half_width_rad
            : sonar->cone_half_width_rad;
    addMeasurement(Scheme::us, sonar->distance_m, sonar->bearing_rad, false, half, dropped,
                   sonar->distance_is_upper_bound);
  }
  for (const auto& o : color->obstacles)
    addMeasurement(Scheme::vc, o.distance_m, o.bearing_rad, true, 0.0, dropped,
                   o.distance_is_upper_bound);
  for (const auto& o : features->obstacles)
    addMeasurement(Scheme::vm, o.distance_m, o.bearing_rad, true, 0.0, dropped,
                   o.distance_is_upper_bound);
  const auto before = measurements_.size();
  std::erase_if(measurements_, [&](const SchemeMeasurement& m) { return contradictedBySonar(m); });
  contradicted = static_cast<int>(before - measurements_.size());
  contradicted_total_ += contradicted;
}

Eigen::Matrix2d ObstacleModel::measurementCovariance(const FusedMeasurement& m, double radial_std,
                                                     double obstacle_speed_mps) const {
  // Figure 3(a): the Gaussian's axes from (d, alpha), widened by both velocities (motion
  // during the exposure and latency blurs where the obstacle is).
  const double inflation = params.robot_velocity_inflation_s * robot_speed_mps_ +
                           params.obstacle_velocity_inflation_s * obstacle_speed_mps;
  const double tangential = params.abs_error_to_std * m.bearing_error_rad * m.distance_m;
  return polarCovariance(m.bearing_rad, radial_std + inflation, tangential + inflation);
}

double ObstacleModel::angularHalfWidth(double distance_m) const {
  return std::atan2(params.obstacle_radius_m, std::max(distance_m, 0.05));
}

double ObstacleModel::rangeVariance(const FusedMeasurement& m) const {
  const double std = params.abs_error_to_std * m.distance_error_m +
                     params.robot_velocity_inflation_s * robot_speed_mps_;
  return std * std;
}

ObstacleModel::CueVelocity ObstacleModel::cueVelocity(const Track& track) const {
  CueVelocity cue;
  if (params.temporal_motion_from_filter) {
    // Until the fixes measure it, the obstacle's motion between the bearings is what the
    // filter knows of it: its velocity, with the larger axis of that velocity's uncertainty
    // (an obstacle assumed still that walks puts its own motion into the parallax).
    cue.velocity_mps = track.filter.velocity();
    cue.std_mps = majorAxisSigma(track.filter.velocityCovariance());
  } else {
    cue.std_mps = params.assumed_velocity_std_mps;
  }
  if (track.fixes.size() < 3) return cue;
  const double span = track.fixes.back().time_s - track.fixes.front().time_s;
  if (span < params.velocity_bootstrap_min_dt_s) return cue;
  // Weighted least-squares line through the fixes: its slope is the velocity (odometry frame).
  double w_sum = 0.0;
  double t_mean = 0.0;
  Eigen::Vector2d p_mean = Eigen::Vector2d::Zero();
  for (const auto& f : track.fixes) {
    const double w = 1.0 / std::max(f.var_m2, 1e-8);
    w_sum += w;
    t_mean += w * f.time_s;
    p_mean += w * f.position_m;
  }
  t_mean /= w_sum;
  p_mean /= w_sum;
  double stt = 0.0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (const auto& f : track.fixes) {
    const double w = 1.0 / std::max(f.var_m2, 1e-8);
    stt += w * (f.time_s - t_mean) * (f.time_s - t_mean);
    stp += w * (f.time_s - t_mean) * (f.position_m - p_mean);
  }
  if (!(stt > 0.0)) return cue;
  const Eigen::Vector2d slope = stp / stt;
  // The fixes share bearings (each pairs the current one with an older one), so their errors
  // are correlated: the formal slope std (1 / sqrt(stt)) would claim far too much. The std
  // comes from the residual scatter, with fixes within fix_decorrelation_s counted as one.
  double residual = 0.0;
  for (const auto& f : track.fixes) {
    const double w = 1.0 / std::max(f.var_m2, 1e-8);
    residual += w * (f.position_m - p_mean - slope * (f.time_s - t_mean)).squaredNorm();
  }
  const double n = static_cast<double>(track.fixes.size());
  const double independent =
      std::clamp(span / std::max(params.fix_decorrelation_s, 1e-3) + 1.0, 2.0, n);
  // Reduced chi^2 of the line (2 axes): scatter beyond the claimed variances widens the std.
  const double reduced_chi2 = std::max(1.0, residual / (2.0 * std::max(n - 2.0, 1.0)));
  const double std = std::sqrt(reduced_chi2 / stt * (n / independent));
  // Keep the assumption until the fixes say more than it does.
  if (!(std < params.assumed_velocity_std_mps)) return cue;
  // Implausible for a walking robot: the fixes are inconsistent (a wrong association, noise
  // parallax); they are rejected, not clipped to a plausible speed.
  if (slope.norm() > params.plausible_speed_mps + 2.0 * std) {
    cue.implausible = true;
    return cue;
  }
  cue.velocity_mps = Eigen::Rotation2Dd(-odometry->pose.rotation_rad) * slope;
  cue.std_mps = std;
  cue.estimated = true;
  return cue;
}

bool ObstacleModel::observable(const Eigen::Vector2d& position_m,
                               const Eigen::Matrix2d& covariance) const {
  const double distance = position_m.norm();
  const double bearing = std::atan2(position_m.y(), position_m.x());
  // The margin at the camera's near edge: the track's std along its line of sight, times the
  // sigmas.
  const double near_margin_m =
      params.camera_near_edge_sigmas > 0.0
          ? params.camera_near_edge_sigmas * polarStd(position_m, covariance).distance_std_m
          : 0.0;
  // No image processed this cycle (a camera scheme that stopped or is not configured): the
  // camera saw nothing, so it did not miss the track either.
  const bool camera_running = color->image_processed || features->image_processed;
  const bool by_camera =
      camera_running && distance - near_margin_m >= params.camera_min_range_m &&
      distance <= params.camera_range_m &&
      std::abs(normalizeAngle(bearing - joints->head_yaw_rad)) <= params.camera_half_fov_rad;
  // The sonar reports the first echo of each cone: beyond it (and in a dropout) it sees
  // nothing, so a track there is not missed by it.
  auto in_cone = [&](double axis_rad, double free_m) {
    return free_m > 0.0 &&
           std::abs(normalizeAngle(bearing - axis_rad)) <= sonar->cone_half_width_rad &&
           distance - params.obstacle_radius_m <= free_m + params.sonar_contradiction_margin_m;
  };
  const bool by_sonar =
      distance <= params.sonar_range_m && (in_cone(sonar->left_axis_rad, sonar->left_free_m) ||
                                           in_cone(sonar->right_axis_rad, sonar->right_free_m));
  return by_camera || by_sonar;
}

void ObstacleModel::observeDirections() {
  if (params.direction_sectors <= 0) return;
  if (!directions_) directions_.emplace(params.direction_sectors);
  const double heading = odometry->pose.rotation_rad;
  const double now = frame->time_s;
  if (color->image_processed || features->image_processed)
    directions_->observe(heading, joints->head_yaw_rad - params.camera_half_fov_rad,
                         joints->head_yaw_rad + params.camera_half_fov_rad, now);
  // A dropout (free 0) is a cone that saw nothing, so it did not look either.
  auto cone = [&](double axis_rad, double free_m) {
    if (free_m > 0.0)
      directions_->observe(heading, axis_rad - sonar->cone_half_width_rad,
                           axis_rad + sonar->cone_half_width_rad, now);
  };
  cone(sonar->left_axis_rad, sonar->left_free_m);
  cone(sonar->right_axis_rad, sonar->right_free_m);
}

double ObstacleModel::applyTemporalCue(Track& track, FusedMeasurement& m, double radial_std) {
  track.corrected = false;
  if (!params.temporal_cues || !m.bearing_known || track.bearings.empty()) return radial_std;
  const BearingObservation current{odometry->pose, m.vision_bearing_rad, frame->time_s};
  const TriangulationLimits limits{params.temporal_min_baseline_m, params.temporal_min_parallax_rad,
                                   params.max_distance_m};
  const double bearing_std = params.abs_error_to_std * m.bearing_error_rad;
  const CueVelocity velocity = cueVelocity(track);
  const Eigen::Vector2d predicted = track.filter.position();
  const Eigen::Vector2d radial =
      predicted.norm() > 1e-6 ? Eigen::Vector2d(predicted.normalized()) : Eigen::Vector2d::UnitX();
  const double predicted_radial_var = radial.dot(track.filter.positionCovariance() * radial);
  double best_std = std::numeric_limits<double>::infinity();
  Triangulation best;
  for (const auto& previous : track.bearings) {
    const double dt = frame->time_s - previous.time_s;
    const Eigen::Vector2d motion = velocity.velocity_mps * dt;
    const Triangulation t = triangulate(previous, current, motion, limits);
    if (!t.valid()) continue;
    // The odometry's rotation between the two bearings is uncertain; the previous bearing
    // carries that error once it is rotated into the current frame. While the robot turns,
    // this and the bearing noise are most of the "parallax".
    const double rotation =
        std::abs(normalizeAngle(odometry->pose.rotation_rad - previous.odometry.rotation_rad));
    const double rotation_std = params.odometry_noise_fraction * rotation;
    const double motion_std = velocity.std_mps * dt;
    const double parallax_std =
        std::sqrt(2.0 * bearing_std * bearing_std + rotation_std * rotation_std);
    // The geometry of the track's predicted position: choosing and weighting by a noise-driven
    // std would favour the pairs whose noise happens to enlarge the parallax, biasing
    // distances short.
    const Eigen::Vector2d predicted_odometry = transformPoint(odometry->pose, predicted);
    const Eigen::Vector2d previous_odometry =
        predicted_odometry - Eigen::Rotation2Dd(odometry->pose.rotation_rad) * motion;
    const Eigen::Vector2d seen_before = inverseTransformPoint(previous.odometry, previous_odometry);
    const BearingObservation expected_previous{
        previous.odometry, std::atan2(seen_before.y(), seen_before.x()), previous.time_s};
    const BearingObservation expected_current{
        odometry->pose, std::atan2(predicted.y(), predicted.x()), frame->time_s};
    // Degenerate: the parallax the geometry gives (and the one measured) must stand out of
    // its noise, else the triangulation is noise divided by noise.
    const Triangulation expected = triangulate(expected_previous, expected_current, motion,
                                               TriangulationLimits{0.0, 0.0, 1e9});
    const double min_parallax = params.temporal_min_parallax_sigmas * parallax_std;
    if (std::abs(t.parallax_rad) < min_parallax || std::abs(expected.parallax_rad) < min_parallax) {
      ++rejected_cues_;
      continue;
    }
    const double std = triangulationDistanceStd(
        expected_previous, expected_current, motion, bearing_std, motion_std,
        params.odometry_noise_fraction * t.baseline_m, rotation_std);
    if (!std::isfinite(std)) continue;
    // Gate by the expected errors: the triangulated distance must agree with the track.
    const double difference = t.distance_m - predicted.norm();
    if (difference * difference > params.temporal_gate * (std * std + predicted_radial_var)) {
      ++rejected_cues_;
      continue;
    }
    if (std < best_std) {
      best_std = std;
      best = t;
    }
  }
  // Degenerate geometry: keep the measured distance. Otherwise combine both distances by
  // inverse variance (single-pair triangulation is noisy with coarse bearings; the Kalman
  // filter then averages the per-frame corrections, whose errors are largely independent).
  if (!best.valid()) return radial_std;
  // Informative triangulations are the fixes the velocity is bootstrapped from.
  if (best_std < radial_std)
    track.fixes.push_back(
        {transformPoint(odometry->pose, best.position_m), frame->time_s, best_std * best_std});
  const double wm = 1.0 / (radial_std * radial_std);
  const double wt = 1.0 / (best_std * best_std);
  m.distance_m = (wm * m.distance_m + wt * best.distance_m) / (wm + wt);
  track.corrected = wt > wm;
  ++temporal_corrections_;
  return std::sqrt(1.0 / (wm + wt));
}

void ObstacleModel::bootstrapVelocity(Track& track) {
  while (!track.fixes.empty() &&
         frame->time_s - track.fixes.front().time_s > params.temporal_history_s)
    track.fixes.pop_front();
  // The corrected positions measure the obstacle's velocity; feed it to the filter once per
  // bootstrap interval (the fixes overlap, so more often would count them twice).
  if (frame->time_s - track.last_bootstrap_s < params.velocity_bootstrap_min_dt_s) return;
  const CueVelocity cue = cueVelocity(track);
  if (cue.implausible) {
    ++rejected_velocities_;
    track.fixes.clear();
    track.last_bootstrap_s = frame->time_s;
    return;
  }
  if (!cue.estimated) return;
  track.filter.updateVelocity(cue.velocity_mps,
                              Eigen::Matrix2d::Identity() * cue.std_mps * cue.std_mps);
  track.filter.clampSpeed(params.max_speed_mps);
  track.last_bootstrap_s = frame->time_s;
}

double ObstacleModel::mergeMahalanobisSquared(const Track& a, const Track& b) const {
  // A scheme's distance error persists over a track's life (a biased size in the image), so
  // the filter's covariance understates how far two tracks of one robot may lie apart along
  // their bearings: each adds its last measurement's expected radial error. Detections of one
  // robot also differ by where on its body they fall (merge_extent_std_m, in every direction).
  const double extent = params.merge_extent_std_m;
  const auto persistent = [extent](const Track& t) {
    const Eigen::Vector2d p = t.filter.position();
    return polarCovariance(std::atan2(p.y(), p.x()), std::hypot(t.distance_std_m, extent), extent);
  };
  return a.filter.mahalanobisSquared(b.filter.position(),
                                     b.filter.positionCovariance() + persistent(a) + persistent(b));
}

int ObstacleModel::mergeTracks() {
  // Established tracks absorb the others: more updates first, then the older (lower id).
  std::vector<std::size_t> order(tracks_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (tracks_[a].updates != tracks_[b].updates) return tracks_[a].updates > tracks_[b].updates;
    return tracks_[a].id < tracks_[b].id;
  });
  std::vector<bool> gone(tracks_.size(), false);
  int merged = 0;
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const std::size_t keep = order[oi];
    if (gone[keep]) continue;
    for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const std::size_t other = order[oj];
      if (gone[other]) continue;
      const Eigen::Vector2d a = tracks_[keep].filter.position();
      const Eigen::Vector2d b = tracks_[other].filter.position();
      const bool duplicate =
          (a - b).norm() < params.merge_distance_m &&
          (params.merge_gate <= 0.0 ||
           mergeMahalanobisSquared(tracks_[keep], tracks_[other]) <= params.merge_gate);
      // Occlusion: the farther of the two, if only cameras saw it, is hidden by the nearer --
      // when the nearer is a confirmed obstacle whose bearing is known (not a sonar cone: a
      // one-off false detection or a cone axis must not swallow a real track).
      const bool other_farther = b.norm() > a.norm();
      const Track& far = other_farther ? tracks_[other] : tracks_[keep];
      const Track& near = other_farther ? tracks_[keep] : tracks_[other];
      const Eigen::Vector2d near_position = near.filter.position();
      const double half_width = angularHalfWidth(near_position.norm());
      const double near_bearing_std =
          polarStd(near_position, near.filter.positionCovariance()).bearing_std_rad;
      const double bearing_difference =
          std::abs(normalizeAngle(std::atan2(a.y(), a.x()) - std::atan2(b.y(), b.x())));
      // A farther track that a camera measured in this very frame, and that has more history
      // than the nearer one, is in view, not hidden: a few false detections in front of a
      // robot must not swallow the robot's track.
      const bool far_seen_now =
          far.last_seen_s == frame->time_s && (far.schemes & (scheme_vc | scheme_vm)) != 0U;
      const bool occluded =
          (far.schemes & scheme_us) == 0U && (!far_seen_now || near.updates >= far.updates) &&
          near.updates >= params.confirmed_updates && near_bearing_std <= half_width &&
          bearing_difference <= half_width + params.occlusion_bearing_margin_rad;
      if (!duplicate && !occluded) continue;
      // A duplicate joins the established track; a hidden track joins the one hiding it.
      const std::size_t winner = duplicate || other_farther ? keep : other;
      const std::size_t loser = winner == keep ? other : keep;
      if (duplicate) {
        tracks_[winner].updates = std::max(tracks_[winner].updates, tracks_[loser].updates);
        tracks_[winner].last_seen_s =
            std::max(tracks_[winner].last_seen_s, tracks_[loser].last_seen_s);
      }
      tracks_[winner].schemes |= tracks_[loser].schemes;
      gone[loser] = true;
      ++merged;
      if (loser == keep) break;
    }
  }
  std::size_t index = 0;
  std::erase_if(tracks_, [&](const Track&) { return gone[index++]; });
  return merged;
}

void ObstacleModel::update(TrackedObstacles& out) {
  const double now = frame->time_s;
  const double dt = last_time_s_ ? std::max(0.0, now - *last_time_s_) : 0.0;
  const Pose2D delta = last_odometry_ ? relative(*last_odometry_, odometry->pose) : Pose2D{};
  robot_speed_mps_ = dt > 0.0 ? delta.translation_m.norm() / dt : 0.0;
  last_time_s_ = now;
  last_odometry_ = odometry->pose;
  temporal_corrections_ = 0;
  rejected_cues_ = 0;

  // 1. Predict every track into this frame; drop stale ones.
  const ObstacleProcessNoise noise{params.acceleration_std_mps2, params.odometry_noise_fraction,
                                   params.odometry_noise_fraction};
  for (auto& track : tracks_) {
    track.filter.predict(delta, dt, noise);
    track.corrected = false;
    track.filter.clampSpeed(params.max_speed_mps);
    while (!track.bearings.empty() &&
           now - track.bearings.front().time_s > params.temporal_history_s)
      track.bearings.pop_front();
  }

  // 2. This frame's measurements, grouped and fused (Eq. 3).
  int dropped = 0;
  int contradicted = 0;
  collectMeasurements(dropped, contradicted);
  const GroupingOptions grouping{params.grouping_gate};
  std::vector<FusedMeasurement> fused;
  for (const auto& group : groupMeasurements(measurements_, grouping))
    fused.push_back(fuseGroup(measurements_, group, params.fusion_weight_exponent));

  // 3. Associate groups with tracks by Mahalanobis distance, closest first.
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  for (std::size_t g = 0; g < fused.size(); ++g) {
    const Eigen::Matrix2d r =
        measurementCovariance(fused[g], params.abs_error_to_std * fused[g].distance_error_m, 0.0);
    const double r_major =
        0.5 * (r.trace() + std::sqrt(std::pow(r(0, 0) - r(1, 1), 2) + 4.0 * r(0, 1) * r(1, 0)));
    const bool range_only = params.sonar_range_update && !fused[g].bearing_known;
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
      if (range_only) {
        // A sonar echo: the track must lie in the cone(s), and its range agree with the echo's.
        const Eigen::Vector2d p = tracks_[t].filter.position();
        const double half_width = fused[g].cone_half_width_rad + angularHalfWidth(p.norm());
        if (std::abs(normalizeAngle(std::atan2(p.y(), p.x()) - fused[g].bearing_rad)) > half_width)
          continue;
        const double d2 =
            tracks_[t].filter.rangeMahalanobisSquared(fused[g].distance_m, rangeVariance(fused[g]));
        if (d2 <= params.sonar_range_gate) candidates.emplace_back(d2, g, t);
        continue;
      }
      const double d2 = tracks_[t].filter.mahalanobisSquared(fused[g].position(), r);
      // Physically, too: a walking robot cannot have moved further than the measurement
      // noise plus plausible_speed_mps times the time it was unseen (a long-unseen track's
      // covariance alone would let false positives far away capture it).
      const double unseen = std::max(0.0, now - tracks_[t].last_seen_s);
      const double reach = params.association_max_jump_m +
                           std::sqrt(params.association_gate * r_major) +
                           params.plausible_speed_mps * unseen;
      const double jump = (fused[g].position() - tracks_[t].filter.position()).norm();
      if (d2 <= params.association_gate && jump <= reach) candidates.emplace_back(d2, g, t);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<int> track_of(fused.size(), -1);
  std::vector<bool> track_used(tracks_.size(), false);
  for (const auto& [d2, g, t] : candidates) {
    if (track_of[g] >= 0 || track_used[t]) continue;
    track_of[g] = static_cast<int>(t);
    track_used[t] = true;
  }
  // A group left over inside the gate of a track that already has one is that obstacle seen
  // by a scheme whose measurement did not group with the others (a tail of its error): it
  // updates that track too instead of starting a duplicate (which would be a phantom).
  std::vector<bool> secondary(fused.size(), false);
  for (const auto& [d2, g, t] : candidates) {
    if (track_of[g] >= 0) continue;
    track_of[g] = static_cast<int>(t);
    secondary[g] = true;
  }

  // 4. Update associated tracks (with temporal cues), start new ones for the rest.
  for (std::size_t g = 0; g < fused.size(); ++g) {
    FusedMeasurement m = fused[g];
    double radial_std = params.abs_error_to_std * m.distance_error_m;
    if (track_of[g] >= 0) {
      Track& track = tracks_[static_cast<std::size_t>(track_of[g])];
      if (now - track.last_seen_s > params.reacquire_after_s) {
        track.filter.resetVelocity(params.initial_velocity_std_mps);
        track.fixes.clear();
        ++reacquisitions_;
      }
      if (!secondary[g]) {
        radial_std = applyTemporalCue(track, m, radial_std);
        bootstrapVelocity(track);
      }
      const double speed = track.filter.velocity().norm();
      if (params.sonar_range_update && !m.bearing_known)
        track.filter.updateRange(m.distance_m, rangeVariance(m));
      else
        track.filter.updatePosition(m.position(), measurementCovariance(m, radial_std, speed));
      track.filter.clampSpeed(params.max_speed_mps);
      track.last_seen_s = now;
      ++track.updates;
      track.schemes = secondary[g] ? track.schemes | m.schemes : m.schemes;
      track.distance_std_m = radial_std;
      if (m.bearing_known && !secondary[g])
        track.bearings.push_back({odometry->pose, m.vision_bearing_rad, now});
    } else if (static_cast<int>(tracks_.size()) < params.max_tracks) {
      Track track;
      track.id = next_id_++;
      track.filter = ObstacleKalmanFilter(m.position(), measurementCovariance(m, radial_std, 0.0),
                                          params.initial_velocity_std_mps);
      track.last_seen_s = now;
      track.updates = 1;
      track.schemes = m.schemes;
      track.distance_std_m = radial_std;
      if (m.bearing_known) track.bearings.push_back({odometry->pose, m.vision_bearing_rad, now});
      tracks_.push_back(std::move(track));
    }
  }

  // 5. Stale tracks go, after this frame's measurements had their chance: a track counts the
  // time a sensor should have seen it and did not (missed_s), and is dropped after
  // stale_time_s of that; outside every sensor's view (the head looks elsewhere) it is
  // predicted for unobserved_stale_time_s since it was last seen.
  for (auto& track : tracks_) {
    if (track.last_seen_s == now)
      track.missed_s = 0.0;
    else if (observable(track.filter.position(), track.filter.positionCovariance()))
      track.missed_s += dt;
  }
  std::erase_if(tracks_, [&](const Track& t) {
    const double unseen = now - t.last_seen_s;
    const bool near = t.filter.position().norm() < params.near_memory_distance_m;
    if (unseen > (near ? params.near_unobserved_stale_time_s : params.unobserved_stale_time_s))
      return true;
    if (t.updates < params.confirmed_updates && unseen > params.tentative_stale_time_s) return true;
    return t.missed_s > params.stale_time_s;
  });

  // 6. Duplicates and occluded camera-only tracks join the obstacle they are.
  const int merged = mergeTracks();
  merged_total_ += merged;

  // 7. Report.
  out.obstacles.clear();
  for (const auto& track : tracks_) {
    if (track.updates < params.min_updates) continue;
    TrackedObstacle o;
    o.id = track.id;
    o.position_m = track.filter.position();
    o.velocity_mps = track.filter.velocity();
    o.position_covariance = track.filter.positionCovariance();
    o.velocity_covariance = track.filter.velocityCovariance();
    o.distance_m = o.position_m.norm();
    o.bearing_rad = std::atan2(o.position_m.y(), o.position_m.x());
    o.last_seen_s = track.last_seen_s;
    o.updates = track.updates;
    o.schemes = track.schemes;
    const PolarStd spread = polarStd(o.position_m, o.position_covariance);
    o.distance_std_m = spread.distance_std_m;
    o.bearing_std_rad = spread.bearing_std_rad;
    o.temporally_corrected = track.corrected;
    o.confirmed = track.updates >= params.confirmed_updates;
    out.obstacles.push_back(o);
  }
  out.merged_tracks = merged;
  out.contradicted_measurements = contradicted;
  out.contradicted_total += contradicted;
  out.dropped_measurements = dropped;
  out.dropped_total += dropped;
  out.temporal_corrections = temporal_corrections_;
  out.rejected_temporal_cues = rejected_cues_;
  observeDirections();
  if (directions_)
    out.direction_unseen_s =
        directions_->unseen(odometry->pose.rotation_rad, now, params.direction_unseen_cap_s);
  else
    out.direction_unseen_s.clear();
}

CUEFUSION_MODULE(ObstacleModel, "Modeling")

}  // namespace cuefusion
