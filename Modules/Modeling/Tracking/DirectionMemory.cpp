#include "Modules/Modeling/Tracking/DirectionMemory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cuefusion {

namespace {
constexpr double kPi = std::numbers::pi;
}

DirectionMemory::DirectionMemory(int sectors)
    : last_seen_s_(static_cast<std::size_t>(std::max(1, sectors)),
                   -std::numeric_limits<double>::infinity()) {}

void DirectionMemory::observe(double heading_rad, double low_rad, double high_rad, double time_s) {
  if (!std::isfinite(heading_rad) || !std::isfinite(low_rad) || !std::isfinite(high_rad) ||
      !std::isfinite(time_s) || high_rad < low_rad)
    return;
  const int n = sectors();
  // Walk the span sector by sector from its low end (wrapping), so that a span narrower than a
  // sector still marks the one or two it overlaps.
  const double span = std::min(high_rad - low_rad, 2.0 * kPi);
  const int first = directionSector(heading_rad + low_rad, n);
  const int last = directionSector(heading_rad + low_rad + span, n);
  const int count = span >= 2.0 * kPi - 1e-12 ? n : ((last - first + n) % n) + 1;
  for (int k = 0; k < count; ++k) {
    double& seen = last_seen_s_[static_cast<std::size_t>((first + k) % n)];
    seen = std::max(seen, time_s);
  }
}

std::vector<double> DirectionMemory::unseen(double heading_rad, double time_s, double cap_s) const {
  const int n = sectors();
  std::vector<double> ages(static_cast<std::size_t>(n), cap_s);
  if (!std::isfinite(heading_rad) || !std::isfinite(time_s)) return ages;
  for (int k = 0; k < n; ++k) {
    const double centre = directionSectorCentre(k, n);  // robot frame
    const double seen =
        last_seen_s_[static_cast<std::size_t>(directionSector(heading_rad + centre, n))];
    ages[static_cast<std::size_t>(k)] = std::clamp(time_s - seen, 0.0, cap_s);
  }
  return ages;
}

}  // namespace cuefusion
