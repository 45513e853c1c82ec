#include "Apps/Common/TrackingQuality.h"

#include <Eigen/Dense>
#include <limits>
#include <utility>

namespace cuefusion::app {

void TrackingQuality::add(double time_s, const TrackedObstacles& tracks, const GroundTruth& truth) {
  if (!truth.valid) return;
  ++cycles_;
  recordLastSightings(time_s, tracks, truth);
  for (const auto& o : truth.obstacles) {
    if (!o.is_robot || o.distance_m >= options_.near_m) continue;
    ++near_;
    const TrackedObstacle* nearest = nullptr;
    double nearest_m = std::numeric_limits<double>::infinity();
    for (const auto& t : tracks.obstacles) {
      const double d = (t.position_m - o.position_m).norm();
      if (t.confirmed && d < nearest_m) {
        nearest_m = d;
        nearest = &t;
      }
    }
    if (nearest == nullptr || nearest_m > options_.match_m) {
      ++missed_;
      continue;
    }
    ++matched_;
    const Eigen::Vector2d error = nearest->position_m - o.position_m;
    position_error_sum_ += error.norm();
    velocity_error_sum_ += (nearest->velocity_mps - o.velocity_mps).norm();
    nees_sum_ += error.dot(nearest->position_covariance.ldlt().solve(error));
  }
  for (const auto& t : tracks.obstacles) {
    if (!t.confirmed || t.position_m.norm() >= options_.near_m) continue;
    bool explained = false;
    for (const auto& o : truth.obstacles)
      explained = explained || (t.position_m - o.position_m).norm() < options_.phantom_clear_m;
    if (!explained) ++phantoms_;
  }
}

void TrackingQuality::recordLastSightings(double time_s, const TrackedObstacles& tracks,
                                          const GroundTruth& truth) {
  std::map<int, double> pending;
  for (const auto& t : tracks.obstacles) {
    if (!t.confirmed) continue;
    const auto previous = last_sighting_error_.find(t.id);
    if (t.last_seen_s < time_s) {
      if (previous == last_sighting_error_.end()) continue;
      if (time_s - t.last_seen_s >= options_.left_view_after_s) {
        ++left_view_;
        left_view_velocity_error_sum_ += previous->second;
      } else {
        pending.insert(*previous);
      }
      continue;
    }
    // Seen this cycle: remember how wrong its velocity is now, if it is a true robot's track.
    const GroundTruthObstacle* nearest = nullptr;
    double nearest_m = options_.match_m;
    for (const auto& o : truth.obstacles) {
      const double d = (t.position_m - o.position_m).norm();
      if (o.is_robot && d <= nearest_m) {
        nearest_m = d;
        nearest = &o;
      }
    }
    if (nearest != nullptr) pending[t.id] = (t.velocity_mps - nearest->velocity_mps).norm();
  }
  // Tracks that were dropped (or left the view) are forgotten with the rest.
  last_sighting_error_ = std::move(pending);
}

void TrackingQuality::merge(const TrackingQuality& other) {
  cycles_ += other.cycles_;
  near_ += other.near_;
  missed_ += other.missed_;
  matched_ += other.matched_;
  position_error_sum_ += other.position_error_sum_;
  velocity_error_sum_ += other.velocity_error_sum_;
  nees_sum_ += other.nees_sum_;
  phantoms_ += other.phantoms_;
  left_view_ += other.left_view_;
  left_view_velocity_error_sum_ += other.left_view_velocity_error_sum_;
}

nlohmann::json TrackingQuality::summary() const {
  auto ratio = [](double sum, long n) -> nlohmann::json {
    if (n == 0) return nullptr;
    return sum / static_cast<double>(n);
  };
  return {{"near_obstacle_cycles", near_},
          {"missed_fraction", ratio(static_cast<double>(missed_), near_)},
          {"position_error_m", ratio(position_error_sum_, matched_)},
          {"velocity_error_mps", ratio(velocity_error_sum_, matched_)},
          {"position_nees", ratio(nees_sum_, matched_)},
          {"phantoms_per_cycle", ratio(static_cast<double>(phantoms_), cycles_)},
          {"left_view", left_view_},
          {"velocity_error_left_view_mps", ratio(left_view_velocity_error_sum_, left_view_)}};
}

}  // namespace cuefusion::app
