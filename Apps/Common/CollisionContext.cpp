#include "Apps/Common/CollisionContext.h"

#include <cmath>

namespace cuefusion::app {

void CollisionContext::add(double time_s, const TrackedObstacles& tracks,
                           const GroundTruth& truth) {
  now_s_ = time_s;
  if (!truth.valid) return;
  for (const auto& o : truth.obstacles) {
    if (!o.is_robot || !o.position_m.allFinite()) continue;
    History& h = robots_[o.id];
    h.seen_s = time_s;
    h.distance_m = o.position_m.norm();
    h.bearing_rad = std::atan2(o.position_m.y(), o.position_m.x());
    for (const auto& t : tracks.obstacles)
      if (t.confirmed && (t.position_m - o.position_m).norm() <= options_.match_m)
        h.tracked_s = time_s;
    if (h.distance_m >= options_.blind_m)
      h.too_near_since_s.reset();
    else if (!h.too_near_since_s)
      h.too_near_since_s = time_s;
  }
}

std::optional<PartnerContext> CollisionContext::partner(int robot_id) const {
  const auto it = robots_.find(robot_id);
  if (it == robots_.end() || it->second.seen_s != now_s_) return std::nullopt;
  const History& h = it->second;
  PartnerContext c;
  c.bearing_rad = h.bearing_rad;
  c.distance_m = h.distance_m;
  if (h.tracked_s) c.untracked_s = now_s_ - *h.tracked_s;
  if (h.too_near_since_s) c.too_near_s = now_s_ - *h.too_near_since_s;
  return c;
}

}  // namespace cuefusion::app
