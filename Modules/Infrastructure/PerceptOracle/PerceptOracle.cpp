#include "Modules/Infrastructure/PerceptOracle/PerceptOracle.h"

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "Framework/Error.h"
#include "Framework/Math/Pose2DMath.h"
#include "Framework/ModuleRegistry.h"
#include "Sim2D/Rng.h"

namespace cuefusion {

namespace {

/// One stream per (seed, robot, scheme), so the schemes' draws do not disturb each other.
std::mt19937_64 schemeRng(std::uint64_t seed, int robot_id, std::uint64_t scheme) {
  using sim2d::mixSeed;
  return std::mt19937_64(
      mixSeed(mixSeed(seed) ^ mixSeed(static_cast<std::uint64_t>(robot_id) * 4 + scheme)));
}

}  // namespace

bool hiddenBehindNearer(const GroundTruthObstacle& o, const std::vector<GroundTruthObstacle>& all) {
  for (const auto& p : all) {
    if (p.id == o.id || !(p.distance_m < o.distance_m) || !(p.distance_m > p.radius_m)) continue;
    const double half_width = std::asin(p.radius_m / p.distance_m);
    if (std::abs(normalizeAngle(o.bearing_rad - p.bearing_rad)) < half_width) return true;
  }
  return false;
}

double OracleSchemeParameters::detectionRateAt(double distance_m) const {
  const auto& knots = detection_rate_by_distance;
  if (knots.empty()) return detection_rate;
  if (distance_m <= knots.front()[0]) return knots.front()[1];
  for (std::size_t i = 1; i < knots.size(); ++i) {
    if (distance_m > knots[i][0]) continue;
    const double t = (distance_m - knots[i - 1][0]) / (knots[i][0] - knots[i - 1][0]);
    return knots[i - 1][1] + t * (knots[i][1] - knots[i - 1][1]);
  }
  return knots.back()[1];
}

std::string oracleSchemeProblem(const OracleSchemeParameters& scheme) {
  const auto& knots = scheme.detection_rate_by_distance;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const std::string at = "detection_rate_by_distance[" + std::to_string(i) + "]";
    if (knots[i].size() != 2) return at + " must be [distance_m, rate]";
    if (!(knots[i][0] >= 0.0) || !(knots[i][1] >= 0.0 && knots[i][1] <= 1.0))
      return at + " must have a distance >= 0 and a rate in [0, 1], got [" +
             std::to_string(knots[i][0]) + ", " + std::to_string(knots[i][1]) + "]";
    if (i > 0 && !(knots[i][0] > knots[i - 1][0]))
      return at + " must lie beyond the knot before it (ascending distances)";
  }
  if (!(scheme.hidden_rate_factor >= 0.0 && scheme.hidden_rate_factor <= 1.0))
    return "hidden_rate_factor must lie in [0, 1], got " +
           std::to_string(scheme.hidden_rate_factor);
  return {};
}

void PerceptOracle::start(const ModuleContext& context) {
  for (const auto& [name, scheme] :
       {std::pair{"color", &params.color}, std::pair{"feature", &params.feature},
        std::pair{"sonar", &params.sonar}}) {
    if (const std::string problem = oracleSchemeProblem(*scheme); !problem.empty())
      throw Error(std::string("PerceptOracle ") + name + "." + problem);
  }
  if (!params.sonar.detection_rate_by_distance.empty() || params.sonar.hidden_rate_factor != 1.0)
    throw Error(
        "PerceptOracle sonar.detection_rate_by_distance / sonar.hidden_rate_factor: only the "
        "camera schemes (color, feature) have them");
  robot_id_ = context.robot_id;
  for (std::uint64_t scheme = 0; scheme < rngs_.size(); ++scheme)
    rngs_[scheme] = schemeRng(params.seed, robot_id_, scheme);
}

std::vector<ImageObstacle> PerceptOracle::camera(const OracleSchemeParameters& scheme,
                                                 std::mt19937_64& rng) {
  std::vector<ImageObstacle> found;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double half_fov = 0.5 * scheme.field_of_view_rad;
  for (const auto& o : truth->obstacles) {
    // One detection draw per obstacle; noise is drawn only for reported ones (the
    // expensive part), which keeps runs deterministic for the same inputs.
    const double detect = unit(rng);
    if (scheme.robots_only && !o.is_robot) continue;
    if (o.distance_m > scheme.max_range_m || o.distance_m < scheme.min_range_m) continue;
    if (std::abs(normalizeAngle(o.bearing_rad - joints->head_yaw_rad)) > half_fov) continue;
    double rate = scheme.detectionRateAt(o.distance_m);
    if (scheme.hidden_rate_factor != 1.0 && hiddenBehindNearer(o, truth->obstacles))
      rate *= scheme.hidden_rate_factor;
    if (detect >= rate) continue;
    const double dn = normal(rng);
    const double bn = normal(rng);
    ImageObstacle percept;
    percept.distance_m = std::max(0.0, o.distance_m * (1.0 + scheme.distance_noise * dn));
    percept.bearing_rad = normalizeAngle(o.bearing_rad + scheme.bearing_noise_rad * bn);
    if (o.in_view) {
      percept.x_px = o.box_x_px;
      percept.y_px = o.box_y_px;
      percept.width_px = o.box_width_px;
      percept.height_px = o.box_height_px;
    }
    percept.score = 1.0;
    found.push_back(percept);
  }
  if (unit(rng) < scheme.false_positive_rate) {
    ImageObstacle phantom;
    phantom.distance_m = 0.5 + unit(rng) * std::max(0.0, scheme.max_range_m - 0.5);
    phantom.bearing_rad = normalizeAngle(joints->head_yaw_rad + (unit(rng) - 0.5) * 2 * half_fov);
    phantom.score = 1.0;
    found.push_back(phantom);
  }
  return found;
}

void PerceptOracle::update(ColorObstaclePercept& out) {
  out.image_processed = truth->valid;
  if (truth->valid) out.obstacles = camera(params.color, rngs_[0]);
}

void PerceptOracle::update(FeatureObstaclePercept& out) {
  out.image_processed = truth->valid;
  if (!truth->valid) return;
  out.obstacles = camera(params.feature, rngs_[1]);
  out.features = static_cast<int>(out.obstacles.size());
  out.obstacle_matches = out.features;
}

void PerceptOracle::update(SonarObstaclePercept& out) {
  if (!truth->valid) return;
  const auto& scheme = params.sonar;
  auto& rng = rngs_[2];
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double half_cone = 0.5 * scheme.field_of_view_rad;
  double left = INFINITY;
  double right = INFINITY;
  for (const auto& o : truth->obstacles) {
    const double detect = unit(rng);
    if (scheme.robots_only && !o.is_robot) continue;
    if (detect >= scheme.detection_rate) continue;
    // Sonar measures the nearest surface, not the centre.
    const double surface = std::max(params.sonar_min_range_m, o.distance_m - o.radius_m);
    if (surface > scheme.max_range_m) continue;
    if (std::abs(normalizeAngle(o.bearing_rad - params.sonar_left_axis_rad)) <= half_cone)
      left = std::min(left, surface);
    if (std::abs(normalizeAngle(o.bearing_rad - params.sonar_right_axis_rad)) <= half_cone)
      right = std::min(right, surface);
  }
  const double fp = unit(rng);
  const double fp_range = unit(rng);
  const double fp_side = unit(rng);
  const double noise = normal(rng);
  if (fp < scheme.false_positive_rate) {
    const double d =
        params.sonar_min_range_m + fp_range * (scheme.max_range_m - params.sonar_min_range_m);
    (fp_side < 0.5 ? left : right) = std::min(fp_side < 0.5 ? left : right, d);
  }
  out.left_axis_rad = params.sonar_left_axis_rad;
  out.right_axis_rad = params.sonar_right_axis_rad;
  out.cone_half_width_rad = half_cone;
  if (!std::isfinite(left) && !std::isfinite(right)) return;
  out.valid = true;
  using Side = SonarObstaclePercept::Side;
  // Within 0.15 m of each other the two cones see one obstacle ahead (as SonarModel decides).
  if (std::isfinite(left) && std::isfinite(right) && std::abs(left - right) <= 0.15) {
    out.side = Side::both;
    out.distance_m = std::min(left, right);
    out.bearing_rad = 0.5 * (params.sonar_left_axis_rad + params.sonar_right_axis_rad);
  } else if (left < right) {
    out.side = Side::left;
    out.distance_m = left;
    out.bearing_rad = params.sonar_left_axis_rad;
  } else {
    out.side = Side::right;
    out.distance_m = right;
    out.bearing_rad = params.sonar_right_axis_rad;
  }
  out.distance_m =
      std::max(params.sonar_min_range_m, out.distance_m * (1.0 + scheme.distance_noise * noise));
  out.distance_is_upper_bound = out.distance_m <= params.sonar_min_range_m;
}

CUEFUSION_MODULE(PerceptOracle, "Infrastructure")

}  // namespace cuefusion
