#include "Apps/Common/TruthCleanedPercept.h"

#include <cmath>

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion::app {

FeatureObstaclePercept cleanedByTruth(const FeatureObstaclePercept& percept,
                                      const GroundTruthObstacle* truth, double max_relative_error) {
  FeatureObstaclePercept cleaned = percept;
  cleaned.obstacles.clear();
  if (truth == nullptr) return cleaned;
  const ImageObstacle* nearest = nullptr;
  double nearest_difference = 0.0;
  for (const auto& o : percept.obstacles) {
    const double difference = std::abs(normalizeAngle(o.bearing_rad - truth->bearing_rad));
    if (nearest == nullptr || difference < nearest_difference) {
      nearest = &o;
      nearest_difference = difference;
    }
  }
  if (nearest != nullptr &&
      std::abs(nearest->distance_m - truth->distance_m) <= max_relative_error * truth->distance_m)
    cleaned.obstacles.push_back(*nearest);
  return cleaned;
}

}  // namespace cuefusion::app
