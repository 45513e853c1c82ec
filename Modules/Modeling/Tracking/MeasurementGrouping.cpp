#include "Modules/Modeling/Tracking/MeasurementGrouping.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion {
namespace {

/// How far apart a and b are, in units of their allowed difference (<= 1: compatible).
double normalisedDifference(const SchemeMeasurement& a, const SchemeMeasurement& b,
                            const GroupingOptions& options) {
  const double distance_allowed = options.gate * (a.distance_error_m + b.distance_error_m);
  double worst = std::abs(a.distance_m - b.distance_m) / std::max(distance_allowed, 1e-9);
  if (a.bearing_known && b.bearing_known) {
    const double allowed = options.gate * (a.bearing_error_rad + b.bearing_error_rad);
    worst = std::max(
        worst, std::abs(normalizeAngle(a.bearing_rad - b.bearing_rad)) / std::max(allowed, 1e-9));
  } else if (a.bearing_known != b.bearing_known) {
    // A cone (US) and a bearing: the bearing must lie in the cone, widened by its error.
    const SchemeMeasurement& cone = a.bearing_known ? b : a;
    const SchemeMeasurement& ray = a.bearing_known ? a : b;
    const double allowed = cone.cone_half_width_rad + options.gate * ray.bearing_error_rad;
    worst = std::max(worst, std::abs(normalizeAngle(ray.bearing_rad - cone.bearing_rad)) /
                                std::max(allowed, 1e-9));
  }
  return worst;
}

}  // namespace

bool compatible(const SchemeMeasurement& a, const SchemeMeasurement& b,
                const GroupingOptions& options) {
  if (a.scheme == b.scheme) return false;
  return normalisedDifference(a, b, options) <= 1.0;
}

std::vector<std::vector<int>> groupMeasurements(const std::vector<SchemeMeasurement>& measurements,
                                                const GroupingOptions& options) {
  const int n = static_cast<int>(measurements.size());
  std::vector<int> group_of(static_cast<std::size_t>(n));
  std::vector<std::vector<int>> groups;
  for (int i = 0; i < n; ++i) {
    group_of[static_cast<std::size_t>(i)] = i;
    groups.push_back({i});
  }
  // Candidate pairs, closest first (ties by index: deterministic).
  std::vector<std::tuple<double, int, int>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const auto& a = measurements[static_cast<std::size_t>(i)];
      const auto& b = measurements[static_cast<std::size_t>(j)];
      if (!compatible(a, b, options)) continue;
      pairs.emplace_back(normalisedDifference(a, b, options), i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [cost, i, j] : pairs) {
    const int gi = group_of[static_cast<std::size_t>(i)];
    const int gj = group_of[static_cast<std::size_t>(j)];
    if (gi == gj) continue;
    auto& a = groups[static_cast<std::size_t>(gi)];
    auto& b = groups[static_cast<std::size_t>(gj)];
    bool ok = true;
    for (int x : a)
      for (int y : b)
        ok = ok && compatible(measurements[static_cast<std::size_t>(x)],
                              measurements[static_cast<std::size_t>(y)], options);
    if (!ok) continue;
    for (int y : b) {
      a.push_back(y);
      group_of[static_cast<std::size_t>(y)] = gi;
    }
    b.clear();
  }
  std::vector<std::vector<int>> result;
  for (auto& g : groups) {
    if (g.empty()) continue;
    std::sort(g.begin(), g.end());
    result.push_back(g);
  }
  return result;
}

FusedMeasurement fuseGroup(const std::vector<SchemeMeasurement>& measurements,
                           const std::vector<int>& group, double weight_exponent) {
  FusedMeasurement out;
  const auto weight = [weight_exponent](double error, double floor) {
    return 1.0 / std::pow(std::max(error, floor), weight_exponent);
  };
  double wd_sum = 0.0;
  double wb_sum = 0.0;
  for (int index : group) {
    const auto& m = measurements[static_cast<std::size_t>(index)];
    out.schemes |= schemeBit(m.scheme);
    wd_sum += weight(m.distance_error_m, 1e-6);
    if (m.bearing_known) wb_sum += weight(m.bearing_error_rad, 1e-9);
  }
  // Bearings are averaged as offsets from a reference member, so +-pi wraps do no harm.
  double reference = 0.0;
  for (int index : group) {
    const auto& m = measurements[static_cast<std::size_t>(index)];
    if (m.bearing_known) {
      reference = m.bearing_rad;
      break;
    }
  }
  double distance = 0.0;
  double distance_var = 0.0;
  double bearing_offset = 0.0;
  double bearing_var = 0.0;
  for (int index : group) {
    const auto& m = measurements[static_cast<std::size_t>(index)];
    const double wd = weight(m.distance_error_m, 1e-6) / wd_sum;
    distance += wd * m.distance_m;
    distance_var += wd * wd * m.distance_error_m * m.distance_error_m;
    if (m.bearing_known) {
      const double wb = weight(m.bearing_error_rad, 1e-9) / wb_sum;
      bearing_offset += wb * normalizeAngle(m.bearing_rad - reference);
      bearing_var += wb * wb * m.bearing_error_rad * m.bearing_error_rad;
    }
  }
  out.distance_m = distance;
  out.distance_error_m = std::sqrt(distance_var);
  if (wb_sum > 0.0) {
    out.bearing_known = true;
    out.bearing_rad = normalizeAngle(reference + bearing_offset);
    out.vision_bearing_rad = out.bearing_rad;
    out.bearing_error_rad = std::sqrt(bearing_var);
  } else {
    // Only the sonar saw it: the cone axis, with the error of a uniform bearing in the cone.
    const auto& m = measurements[static_cast<std::size_t>(group.front())];
    out.bearing_known = false;
    out.bearing_rad = m.bearing_rad;
    out.cone_half_width_rad = m.cone_half_width_rad;
    out.bearing_error_rad = m.cone_half_width_rad / std::sqrt(3.0);
  }
  return out;
}

}  // namespace cuefusion
