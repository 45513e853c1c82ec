#include "Apps/Common/CognitionTrace.h"

#include <cmath>
#include <vector>

#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Modeling/TrackedObstacles.h"
#include "Representations/Motion/WalkRequest.h"
#include "Representations/Perception/ColorObstaclePercept.h"
#include "Representations/Perception/FeatureObstaclePercept.h"
#include "Representations/Sensing/SonarObstaclePercept.h"
#include "Representations/Sim2D/GroundTruth.h"
#include "Sim2D/Simulator.h"

namespace cuefusion::app {

void printCognitionTrace(std::FILE* out, const std::string& label, std::uint64_t seed,
                         sim2d::Simulator& sim, int robot_id) {
  constexpr std::int64_t kEveryCycles = 3;  // 0.1 s at 30 Hz
  Cognition* cognition = sim.cognition(robot_id);
  if (cognition == nullptr || sim.cycle() % kEveryCycles != 0) return;
  Blackboard& bb = cognition->blackboard();
  const Pose2D pose = sim.robotPose(robot_id);
  const WalkRequest& w = bb.get<WalkRequest>();
  const double head_yaw = bb.get<JointAngles>().head_yaw_rad;
  std::fprintf(out, "trace %s %llu t %.1f pose %.2f %.2f %.2f walk %.2f %.2f %.2f head %.2f |",
               label.c_str(), static_cast<unsigned long long>(seed), sim.time_s(),
               pose.translation_m.x(), pose.translation_m.y(), pose.rotation_rad, w.vx_mps,
               w.vy_mps, w.omega_radps, head_yaw);
  for (const auto& o : bb.get<TrackedObstacles>().obstacles)
    std::fprintf(out, " T%d(%.2f %.2f v %.2f %.2f u%d s %.2f %.2f a %.1f m%u%s)", o.id,
                 o.position_m.x(), o.position_m.y(), o.velocity_mps.x(), o.velocity_mps.y(),
                 o.updates, std::sqrt(o.position_covariance.trace() / 2.0),
                 std::sqrt(o.velocity_covariance.trace() / 2.0), sim.time_s() - o.last_seen_s,
                 o.schemes, o.temporally_corrected ? " eq4" : "");
  std::fprintf(out, " |");
  // This cycle's percepts as robot-frame points: colour (C), MSER-SIFT (M), sonar (S); "C<"
  // is a distance that is only an upper bound.
  auto points = [out](char scheme, const std::vector<ImageObstacle>& percepts) {
    for (const auto& o : percepts)
      std::fprintf(out, " %c%s(%.2f %.2f)", scheme, o.distance_is_upper_bound ? "<" : "",
                   o.distance_m * std::cos(o.bearing_rad), o.distance_m * std::sin(o.bearing_rad));
  };
  points('C', bb.get<ColorObstaclePercept>().obstacles);
  points('M', bb.get<FeatureObstaclePercept>().obstacles);
  if (const auto& us = bb.get<SonarObstaclePercept>(); us.valid)
    std::fprintf(out, " S(%.2f %.2f)", us.distance_m * std::cos(us.bearing_rad),
                 us.distance_m * std::sin(us.bearing_rad));
  std::fprintf(out, " |");
  for (const auto& o : bb.get<GroundTruth>().obstacles)
    if (o.distance_m < 2.5)
      std::fprintf(out, " G%d(%.2f %.2f v %.2f %.2f)", o.id, o.position_m.x(), o.position_m.y(),
                   o.velocity_mps.x(), o.velocity_mps.y());
  std::fprintf(out, "\n");
}

}  // namespace cuefusion::app
