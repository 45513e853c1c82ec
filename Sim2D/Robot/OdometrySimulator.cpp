#include "Sim2D/Robot/OdometrySimulator.h"

#include "Framework/Math/Pose2DMath.h"

namespace cuefusion::sim2d {

double OdometrySimulator::gaussian(double sigma) {
  if (sigma <= 0.0) return 0.0;  // no draw: zero noise leaves the stream and the value exact
  return sigma * normal_(rng_);
}

void OdometrySimulator::addStep(const Pose2D& before, const Pose2D& after) {
  Pose2D delta = relative(before, after);
  const double length_m = delta.translation_m.norm();
  delta.translation_m *= 1.0 + noise_.translation_scale_error + gaussian(noise_.translation_noise);
  delta.rotation_rad =
      delta.rotation_rad * (1.0 + noise_.rotation_scale_error + gaussian(noise_.rotation_noise)) +
      gaussian(noise_.rotation_drift_radpm * length_m);
  pose_ = compose(pose_, delta);
}

}  // namespace cuefusion::sim2d
